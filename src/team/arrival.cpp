#include "team/arrival.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <queue>
#include <stdexcept>

namespace uav::team {
namespace {

/// The length of one holding circle, km; 0 (none flown) below a metre's thousandth, where
/// circles would not change the arrival in floating point.
double circleKm(const Approach& a) {
  const double c = 2.0 * std::numbers::pi * a.turnRadiusKm;
  return c < 1e-6 ? 0.0 : c;
}

/// Holding circles k of UAV `a` with which it can arrive in [from, to]: its arrival with k
/// circles spans [(L + k C) / maxSpeed, (L + k C) / minSpeed]. {first, last}; first > last when
/// none can.
std::pair<double, double> circlesFor(const Approach& a, double from, double to) {
  const double c = circleKm(a);
  if (c <= 0.0) {  // no circles to fly: only the speed range
    const bool fits = a.lengthKm / a.maxSpeed <= to && a.lengthKm / a.minSpeed >= from;
    return fits ? std::pair{0.0, 0.0} : std::pair{1.0, 0.0};
  }
  const double last = std::floor((to * a.maxSpeed - a.lengthKm) / c);
  const double first = std::max(0.0, std::ceil((from * a.minSpeed - a.lengthKm) / c));
  return {first, last};
}

void check(const Approach& a) {
  if (!(a.minSpeed > 0.0) || !(a.maxSpeed >= a.minSpeed) || !std::isfinite(a.maxSpeed))
    throw std::invalid_argument("synchroniseArrivals: speeds must be 0 < min <= max, finite");
  if (!(a.lengthKm >= 0.0) || !std::isfinite(a.lengthKm) || !(a.turnRadiusKm >= 0.0) ||
      !std::isfinite(a.turnRadiusKm))
    throw std::invalid_argument("synchroniseArrivals: lengths and radii must be finite, >= 0");
}

}  // namespace

std::optional<ArrivalTiming> timingFor(const Approach& a, double commonS, double windowS) {
  const auto [first, last] = circlesFor(a, commonS - windowS, commonS);
  if (first > last) return std::nullopt;
  const double flown = a.lengthKm + first * circleKm(a);
  const double arrival = std::min(commonS, flown / a.minSpeed);  // as late as allowed, <= T
  ArrivalTiming timing;
  timing.holdingCircles = static_cast<int>(first);
  timing.arrivalS = arrival;
  // No way left (already there): nothing to slow down over, it keeps its top speed.
  timing.speed = arrival > 0.0 && flown > 0.0 ? std::clamp(flown / arrival, a.minSpeed, a.maxSpeed)
                                              : a.maxSpeed;
  return timing;
}

Synchronised synchroniseArrivals(const std::vector<Approach>& approaches, double windowS,
                                 double horizonS) {
  if (!(windowS >= 0.0)) throw std::invalid_argument("synchroniseArrivals: negative window");
  for (const Approach& a : approaches) check(a);
  Synchronised out;
  if (approaches.empty()) {
    out.found = true;
    return out;
  }
  // T is the slowest UAV's arrival at its top speed, or the start of a later interval of some
  // UAV (when T passes one, a UAV becomes able to arrive at T; nothing else makes T feasible).
  double earliest = 0.0;
  for (const Approach& a : approaches) earliest = std::max(earliest, a.lengthKm / a.maxSpeed);
  // The candidates in increasing order, merged from each UAV's progression of interval starts
  // (a heap of the next start of each), so that the search stops at the first feasible one.
  using Next = std::pair<double, std::pair<size_t, double>>;  // (start, (uav, circles))
  std::priority_queue<Next, std::vector<Next>, std::greater<Next>> next;
  for (size_t u = 0; u < approaches.size(); ++u) {
    const Approach& a = approaches[u];
    const double c = circleKm(a);
    if (c <= 0.0) continue;
    const double k = std::max(0.0, std::ceil((earliest * a.maxSpeed - a.lengthKm) / c));
    next.push({(a.lengthKm + k * c) / a.maxSpeed, {u, k}});
  }
  auto feasible = [&](double t) {
    for (const Approach& a : approaches) {
      const auto [first, last] = circlesFor(a, t - windowS, t);
      if (first > last) return false;
    }
    return true;
  };
  double t = earliest;
  while (!feasible(t)) {
    // The next start after t (equal starts are tested once).
    while (!next.empty() && next.top().first <= t) {
      const auto [start, uk] = next.top();
      next.pop();
      const Approach& a = approaches[uk.first];
      const double c = circleKm(a);
      next.push({(a.lengthKm + (uk.second + 1) * c) / a.maxSpeed, {uk.first, uk.second + 1}});
    }
    if (next.empty() || next.top().first > horizonS) {
      out.reason = "no common arrival within " + std::to_string(windowS) + " s up to " +
                   std::to_string(horizonS) + " s: the UAVs' speed ranges are too narrow for it";
      return out;
    }
    t = next.top().first;
  }
  out.found = true;
  out.commonS = t;
  double firstArrival = t;
  for (const Approach& a : approaches) {
    // t was found feasible for every UAV; rounding aside, each has a timing for it.
    const std::optional<ArrivalTiming> timing = timingFor(a, t, windowS);
    out.uavs.push_back(timing ? *timing : ArrivalTiming{a.maxSpeed, 0, a.lengthKm / a.maxSpeed});
    firstArrival = std::min(firstArrival, out.uavs.back().arrivalS);
  }
  out.spreadS = t - firstArrival;
  return out;
}

}  // namespace uav::team

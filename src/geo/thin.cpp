// Douglas-Peucker, in the battlefield's plane and on the ellipsoid: the same recursion, two
// measures of how far a dropped point lies from the line through the kept ones.
#include <algorithm>
#include <utility>

#include "geo/export.h"
#include "geo/geodesic.h"

namespace uav::geo {

namespace {

/// The indices kept of a line of n points, every dropped point i between kept a and b within
/// tolerance by distance(i, a, b).
template <class Distance>
std::vector<size_t> douglasPeucker(size_t n, double tolerance, const Distance& distance) {
  std::vector<size_t> out;
  if (n <= 2) {
    for (size_t i = 0; i < n; ++i) out.push_back(i);
    return out;
  }
  std::vector<bool> keep(n, false);
  keep.front() = keep.back() = true;
  std::vector<std::pair<size_t, size_t>> stack{{0, n - 1}};  // iterative: no deep recursion
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    double worst = -1;
    size_t at = a;
    for (size_t i = a + 1; i < b; ++i) {
      const double d = distance(i, a, b);
      if (d > worst) worst = d, at = i;
    }
    if (worst > tolerance) {
      keep[at] = true;
      stack.push_back({a, at});
      stack.push_back({at, b});
    }
  }
  for (size_t i = 0; i < n; ++i)
    if (keep[i]) out.push_back(i);
  return out;
}

double crossTrackKm(const planner::Vec2& p, const planner::Vec2& a, const planner::Vec2& b) {
  const planner::Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

}  // namespace

std::vector<size_t> thin(const std::vector<planner::Vec2>& line, double toleranceKm) {
  return douglasPeucker(line.size(), toleranceKm, [&](size_t i, size_t a, size_t b) {
    return crossTrackKm(line[i], line[a], line[b]);
  });
}

std::vector<size_t> thinGeodesic(const std::vector<LatLon>& line, double toleranceM) {
  return douglasPeucker(line.size(), toleranceM, [&](size_t i, size_t a, size_t b) {
    return distanceToGeodesicSegmentM(line[i], line[a], line[b]);
  });
}

}  // namespace uav::geo

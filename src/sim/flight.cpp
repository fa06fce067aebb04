#include "sim/flight.h"

#include <algorithm>
#include <cmath>

namespace uav::sim {

using planner::wrapAngle;

PathFollower::PathFollower(Polyline path) : path_(std::move(path)) {
  cumulative_.assign(path_.size(), 0.0);
  for (size_t i = 1; i < path_.size(); ++i)
    cumulative_[i] = cumulative_[i - 1] + (path_[i] - path_[i - 1]).norm();
  finished_ = path_.size() < 2;
}

Vec2 PathFollower::pointAt(double arc) const {
  if (arc >= cumulative_.back()) return path_.back();
  const size_t i = std::upper_bound(cumulative_.begin() + segment_, cumulative_.end(), arc) -
                   cumulative_.begin();
  const double len = cumulative_[i] - cumulative_[i - 1];
  const double t = len > 0.0 ? (arc - cumulative_[i - 1]) / len : 0.0;
  return path_[i - 1] + t * (path_[i] - path_[i - 1]);
}

void PathFollower::updateProgress(const Vec2& p) {
  // Search a short window ahead only: the nearest point overall may lie on a later pass.
  const double window = progress_ + 10.0;
  double bestDist = INFINITY, bestArc = progress_;
  size_t bestSeg = segment_;
  for (size_t i = segment_; i + 1 < path_.size() && cumulative_[i] <= window; ++i) {
    const Vec2 a = path_[i], b = path_[i + 1];
    const Vec2 q = planner::closestPointOnSegment(a, b, p);
    const double arc = cumulative_[i] + (q - a).norm();
    if (arc < progress_) continue;
    const double d = (p - q).norm();
    if (d < bestDist) {
      bestDist = d;
      bestArc = arc;
      bestSeg = i;
    }
  }
  progress_ = bestArc;
  segment_ = bestSeg;
}

PathFollower::SubStep PathFollower::subStep(FlightState& s, double ds, const FlightLimits& lim,
                                            const planner::ThreatIndex& threats) {
  const double total = cumulative_.back();
  const Vec2 end = path_.back();
  const double maxTurn = lim.maxTurnPerKm * ds;

  // Close to the end with the end ahead within the turn limit: land exactly on it.
  const Vec2 toEnd = end - s.position;
  if (toEnd.norm() <= ds + 1e-9 && total - progress_ <= lim.lookahead + ds) {
    const double turn =
        toEnd.norm() > 1e-12 ? wrapAngle(std::atan2(toEnd.y(), toEnd.x()) - s.heading) : 0.0;
    // The turn limit is per km: a shorter last step allows a proportionally smaller turn.
    if (std::abs(turn) <= lim.maxTurnPerKm * toEnd.norm() &&
        threats.radarMargin(s.position, end) > 0.0) {
      if (toEnd.norm() > 1e-12) s.heading = wrapAngle(s.heading + turn);
      s.position = end;
      progress_ = total;
      finished_ = true;
      return {toEnd.norm() > 1e-12 ? turn : 0.0, toEnd.norm()};
    }
  }

  const Vec2 aim = pointAt(std::min(progress_ + lim.lookahead, total));
  const Vec2 toAim = aim - s.position;
  const double wanted =
      toAim.norm() > 1e-12
          ? std::clamp(wrapAngle(std::atan2(toAim.y(), toAim.x()) - s.heading), -maxTurn, maxTurn)
          : 0.0;

  // Prefer the wanted turn; if that sub-step would touch a kill zone, take the allowed turn
  // closest to it that stays clear (the plan keeps clear, but cutting a corner might not).
  auto stepWith = [&](double turn) {
    const double h = wrapAngle(s.heading + turn);
    return Vec2(s.position + ds * Vec2(std::cos(h), std::sin(h)));
  };
  double turn = wanted;
  if (threats.radarMargin(s.position, stepWith(turn)) <= 0.0) {
    double bestMargin = -INFINITY;
    constexpr int kTries = 24;
    for (int i = 0; i <= kTries; ++i) {
      const double t = -maxTurn + 2.0 * maxTurn * i / kTries;
      const double m = threats.radarMargin(s.position, stepWith(t));
      const bool better =
          (m > 0.0 && (bestMargin <= 0.0 || std::abs(t - wanted) < std::abs(turn - wanted))) ||
          (bestMargin <= 0.0 && m > bestMargin);
      if (better) {
        bestMargin = m;
        turn = t;
      }
    }
  }
  const Vec2 next = stepWith(turn);
  s.heading = wrapAngle(s.heading + turn);
  s.position = next;
  updateProgress(next);
  return {turn, ds};
}

}  // namespace uav::sim

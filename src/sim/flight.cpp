#include "sim/flight.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace uav::sim {

using planner::wrapAngle;

namespace {

/// How much room the UAV at p heading h has to circle at radius r inside the bounds: the least
/// gap between its turn circle and the borders, on the roomier side, km (< 0: neither circle
/// fits). With room >= 0 it can always stay inside by circling.
double roomToCircle(const planner::Rect& b, const Vec2& p, double h, double r) {
  double best = -INFINITY;
  for (double side : {1.0, -1.0}) {
    const Vec2 c = p + side * r * Vec2(-std::sin(h), std::cos(h));
    best = std::max(best, std::min({c.x() - r - b.min.x(), b.max.x() - c.x() - r,
                                    c.y() - r - b.min.y(), b.max.y() - c.y() - r}));
  }
  return best;
}

}  // namespace

double largestTurnRadiusInside(const planner::Rect& b, const FlightState& s) {
  double best = 0.0;
  for (double side : {1.0, -1.0}) {
    const Vec2 n = side * Vec2(-std::sin(s.heading), std::cos(s.heading));
    // The circle's centre p + r n keeps r from each border: r (1 -+ n) <= the gap, per axis.
    double r = INFINITY;
    const double gaps[4] = {s.position.x() - b.min.x(), b.max.x() - s.position.x(),
                            s.position.y() - b.min.y(), b.max.y() - s.position.y()};
    const double coefs[4] = {1.0 - n.x(), 1.0 + n.x(), 1.0 - n.y(), 1.0 + n.y()};
    for (int i = 0; i < 4; ++i)
      if (coefs[i] > 1e-12) r = std::min(r, std::max(gaps[i], 0.0) / coefs[i]);
    best = std::max(best, r);
  }
  return best;
}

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

void PathFollower::updateProgress(const Vec2& p, double turnRadius) {
  // Search a short window ahead only: the nearest point overall may lie on a later pass. A
  // wide turn strays further from the path before it rejoins it.
  const double window = progress_ + std::max(10.0, 4.0 * turnRadius);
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
  // Pursuit of a point `lookahead` km ahead; a UAV whose turn circle is wider than that aims
  // 2.5 turn radii ahead, beyond both its turn circles on a straight path (the paper's UAV,
  // turning at 60 deg/km on a 0.95 km radius, keeps the 2 km lookahead).
  const double radius = lim.turnRadius();
  const bool wideTurns = radius > lim.lookahead;
  const double lookahead = wideTurns ? 2.5 * radius : lim.lookahead;

  // Close to the end with the end ahead within the turn limit: land exactly on it.
  const Vec2 toEnd = end - s.position;
  if (toEnd.norm() <= ds + 1e-9 && total - progress_ <= lookahead + ds) {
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

  const Vec2 aim = pointAt(std::min(progress_ + lookahead, total));
  const Vec2 toAim = aim - s.position;
  double wanted =
      toAim.norm() > 1e-12
          ? std::clamp(wrapAngle(std::atan2(toAim.y(), toAim.x()) - s.heading), -maxTurn, maxTurn)
          : 0.0;

  // A UAV whose turn circle is wider than the lookahead: an aim inside its turn circle on its
  // side cannot be reached by turning towards it (pure pursuit would orbit it for ever): fly
  // straight on until it lies outside the circle, then turn onto it (the loiter-and-approach).
  // A UAV turning tighter, as the paper's, reaches its aims by pursuit: its flights stay as
  // they were.
  if (wideTurns) {
    const double ahead = toAim.dot(Vec2(std::cos(s.heading), std::sin(s.heading)));
    const double aside = std::abs(toAim.dot(Vec2(-std::sin(s.heading), std::cos(s.heading))));
    if (ahead * ahead + (aside - radius) * (aside - radius) < radius * radius) {
      wanted = 0.0;
      loitered_ = true;
    }
  }
  // Two whole turns of heading without a kilometre of progress along the path (outside the
  // end's arrive radius), turns wider than the lookahead: the UAV is circling, and would until
  // the time limit. (A loiter-and-approach turns once at most.)
  if (progress_ > progressMark_ + 1.0) {
    progressMark_ = progress_;
    turnedRad_ = 0.0;
  }
  if (wideTurns && turnedRad_ > 4.0 * std::numbers::pi) {
    trouble_ = FlightTrouble::KeptCircling;
    return {};
  }

  // Prefer the wanted turn; if that sub-step would touch a kill zone or leave the UAV no room
  // to circle inside the battlefield, take the allowed turn closest to it that keeps clear and
  // has room (the plan keeps clear, but cutting a corner might not); failing that, one that
  // keeps clear and inside with the most room; failing that, the clearest.
  auto stepWith = [&](double turn) {
    const double h = wrapAngle(s.heading + turn);
    return Vec2(s.position + ds * Vec2(std::cos(h), std::sin(h)));
  };
  const double tol = lim.bounds.tolerance();
  // A battlefield narrower than the turn circle has room nowhere: then inside is all it asks.
  const bool circleFits = 2.0 * radius <= std::min(lim.bounds.width(), lim.bounds.height());
  // The room after the sub-step with `turn`, which ends at q = stepWith(turn).
  auto room = [&](double turn, const Vec2& q) {
    if (!circleFits) return lim.bounds.contains(q, tol) ? 0.0 : -INFINITY;
    return roomToCircle(lim.bounds, q, wrapAngle(s.heading + turn), radius);
  };
  double turn = wanted;
  Vec2 next = stepWith(turn);
  if (threats.radarMargin(s.position, next) <= 0.0 || room(turn, next) < -tol) {
    // Tiers: 2 clear with room, 1 clear and inside, 0 neither; within a tier 2 the closest to
    // the wanted turn, within tier 1 the most room, within tier 0 the largest margin.
    int bestTier = -1;
    double bestMargin = -INFINITY, bestRoom = -INFINITY;
    constexpr int kTries = 24;
    for (int i = 0; i <= kTries; ++i) {
      const double t = -maxTurn + 2.0 * maxTurn * i / kTries;
      const Vec2 q = stepWith(t);
      const double m = threats.radarMargin(s.position, q);
      const double r = room(t, q);
      const int tier = m > 0.0 ? (r >= -tol ? 2 : lim.bounds.contains(q, tol) ? 1 : 0) : 0;
      bool better = tier > bestTier;
      if (tier == bestTier) {
        if (tier == 2) better = std::abs(t - wanted) < std::abs(turn - wanted);
        if (tier == 1) better = r > bestRoom;
        if (tier == 0) better = m > bestMargin;
      }
      if (better) {
        bestTier = tier;
        bestMargin = m;
        bestRoom = r;
        turn = t;
        next = q;
      }
    }
  }
  if (!lim.bounds.contains(next, tol)) {
    trouble_ = FlightTrouble::CannotStayInside;  // stopped before the border
    return {};
  }
  s.heading = wrapAngle(s.heading + turn);
  s.position = next;
  updateProgress(next, radius);
  if (toEnd.norm() > lim.arriveRadius) turnedRad_ += std::abs(turn);
  return {turn, ds};
}

}  // namespace uav::sim

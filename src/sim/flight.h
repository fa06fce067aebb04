#pragma once
/// Flies the UAV along a plan: fixed sub-steps, heading change bounded per km (the paper's
/// 60 degrees per 1 km step), pure pursuit of a point a little ahead on the path.
#include "planner/geometry.h"
#include "planner/threat_index.h"

namespace uav::sim {

using planner::Polyline;
using planner::Vec2;

/// Where the UAV is and where it points.
struct FlightState {
  Vec2 position{0.0, 0.0};  ///< km
  double heading = 0.0;     ///< rad, 0 = +x, counter-clockwise
};

struct FlightLimits {
  double maxTurnPerKm = M_PI / 3.0;  ///< rad per km flown
  double subStep = 1.0;              ///< km; the paper's 1 km step
  double lookahead = 2.0;            ///< km ahead on the path that the UAV steers at
};

/// Follows one polyline. Progress along it only moves forward, so a path that doubles back
/// near itself is still flown in order.
class PathFollower {
 public:
  PathFollower() = default;
  explicit PathFollower(Polyline path);

  /// Flies `distance` km from `state` (in sub-steps), never entering a radar's kill zone when a
  /// safe heading within the turn limit exists. `onSubStep(prev, next, turn, km)` is called
  /// after each sub-step with the heading change it made (rad) and the distance it flew (km), so
  /// callers can check and record; it returns false to stop the flight there (the UAV was
  /// destroyed). Returns the distance flown, km.
  template <typename OnSubStep>
  double fly(FlightState& state, double distance, const FlightLimits& limits,
             const planner::ThreatIndex& threats, OnSubStep&& onSubStep);

  /// True once the UAV has reached the last point of the path (within one sub-step).
  bool finished() const { return finished_; }
  const Polyline& path() const { return path_; }
  /// Arc length flown along the path so far (of its projection), km.
  double progress() const { return progress_; }

 private:
  struct SubStep {
    double turn = 0.0;    ///< heading change, rad
    double length = 0.0;  ///< km flown; the turn is within maxTurnPerKm * length
  };
  /// One sub-step of at most ds km.
  SubStep subStep(FlightState& s, double ds, const FlightLimits& lim,
                  const planner::ThreatIndex& threats);
  void updateProgress(const Vec2& p);
  Vec2 pointAt(double arc) const;

  Polyline path_;
  std::vector<double> cumulative_;  ///< arc length at each vertex, km
  size_t segment_ = 0;              ///< segment holding progress_
  double progress_ = 0.0;
  bool finished_ = true;
};

template <typename OnSubStep>
double PathFollower::fly(FlightState& state, double distance, const FlightLimits& limits,
                         const planner::ThreatIndex& threats, OnSubStep&& onSubStep) {
  double flown = 0.0;
  while (distance > 1e-12 && !finished_) {
    const double ds = std::min(limits.subStep, distance);
    const FlightState before = state;
    const SubStep step = subStep(state, ds, limits, threats);
    flown += step.length;
    distance -= ds;
    if (!onSubStep(before, state, step.turn, step.length)) break;
  }
  return flown;
}

}  // namespace uav::sim

#pragma once
/// Flies the UAV along a plan: fixed sub-steps, heading change bounded per km (the paper's
/// 60 degrees per 1 km step), pure pursuit of a point a little ahead on the path.
#include <numbers>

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
  double maxTurnPerKm = std::numbers::pi / 3.0;  ///< rad per km flown
  double subStep = 1.0;                          ///< km; the paper's 1 km step
  double lookahead = 2.0;                        ///< km ahead on the path that the UAV steers at
  /// The UAV stays inside: no sub-step ends outside it (FlightTrouble::CannotStayInside when
  /// no heading within the turn limit keeps it in). Unbounded by default.
  planner::Rect bounds{Vec2::Constant(-INFINITY), Vec2::Constant(INFINITY)};
  /// Close enough to the path's end to count as there (the hit radius): the loiter-and-approach
  /// is not needed within it.
  double arriveRadius = 0.0;

  /// The radius of the UAV's tightest turn, km.
  double turnRadius() const { return 1.0 / maxTurnPerKm; }
};

/// Why a flight stopped short of its path's end, besides a kill zone.
enum class FlightTrouble {
  None,
  /// Every heading within the turn limit would leave the battlefield: the UAV stops before it.
  CannotStayInside,
  /// The UAV turned twice round without a kilometre of progress along the path, or without
  /// reaching its end.
  KeptCircling,
};

/// The largest turn radius whose circle, on one side or the other, fits inside `bounds` at `s`
/// (0 on the border heading out), km: what a UAV stopped there would have needed.
double largestTurnRadiusInside(const planner::Rect& bounds, const FlightState& s);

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
  /// What stopped the flight short of the end (None while it can go on). The UAV has not moved
  /// past the point where it stopped.
  FlightTrouble trouble() const { return trouble_; }
  /// True once an aim of a wide-turning UAV lay inside its turn circle, out of reach by
  /// turning, so that it flew straight on until it could turn onto it (the loiter-and-approach).
  bool loitered() const { return loitered_; }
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
  void updateProgress(const Vec2& p, double turnRadius);
  Vec2 pointAt(double arc) const;

  Polyline path_;
  std::vector<double> cumulative_;  ///< arc length at each vertex, km
  size_t segment_ = 0;              ///< segment holding progress_
  double progress_ = 0.0;
  double progressMark_ = 0.0;  ///< progress when it last grew by a kilometre
  double turnedRad_ = 0.0;     ///< heading turned since then, outside the end's arrive radius
  bool finished_ = true;
  bool loitered_ = false;
  FlightTrouble trouble_ = FlightTrouble::None;
};

template <typename OnSubStep>
double PathFollower::fly(FlightState& state, double distance, const FlightLimits& limits,
                         const planner::ThreatIndex& threats, OnSubStep&& onSubStep) {
  double flown = 0.0;
  while (distance > 1e-12 && !finished_ && trouble_ == FlightTrouble::None) {
    const double ds = std::min(limits.subStep, distance);
    const FlightState before = state;
    const SubStep step = subStep(state, ds, limits, threats);
    if (trouble_ != FlightTrouble::None) break;  // not moved
    flown += step.length;
    distance -= ds;
    if (!onSubStep(before, state, step.turn, step.length)) break;
  }
  return flown;
}

}  // namespace uav::sim

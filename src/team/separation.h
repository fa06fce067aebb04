#pragma once
/// Separation between the UAVs of a team, checked on their flown tracks (docs/teams.md): the
/// least distance between every two UAVs over the whole time both fly, exactly between samples
/// (each track is straight between its samples), and the spans where it is less than wanted.
#include <cstddef>
#include <vector>

#include "planner/geometry.h"

namespace uav::team {

struct TimedPoint {
  double timeS = 0.0;
  planner::Vec2 position = planner::Vec2::Zero();  ///< km
};
/// Samples in increasing time; the UAV flies straight between them, and is not in the air
/// before the first or after the last (hit, lost, or landed).
using TimedTrack = std::vector<TimedPoint>;

/// A span of time during which two UAVs were closer than the separation wanted.
struct SeparationConflict {
  size_t a = 0, b = 0;            ///< the two tracks, a < b
  double fromS = 0.0, toS = 0.0;  ///< the span
  double closestKm = 0.0;         ///< their least distance in it
  double closestAtS = 0.0;        ///< when
};

struct SeparationReport {
  double minimumKm = INFINITY;  ///< the least distance of any two UAVs both in the air
  double minimumAtS = 0.0;
  size_t a = 0, b = 0;                        ///< the pair that came closest
  std::vector<SeparationConflict> conflicts;  ///< by pair, then time
};

/// Checks every pair of tracks. Throws std::invalid_argument for samples out of time order.
SeparationReport checkSeparation(const std::vector<TimedTrack>& tracks, double minSeparationKm);

}  // namespace uav::team

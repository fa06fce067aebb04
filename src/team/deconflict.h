#pragma once
/// Separation by timing first (docs/teams.md): UAVs keep their plans and the later ones in
/// priority wait just long enough, before setting off, for their predicted tracks to keep the
/// minimum separation from those before them. Conflicts no wait resolves are reported, for a
/// change of path to resolve.
#include <cstddef>
#include <vector>

#include "planner/geometry.h"
#include "team/separation.h"

namespace uav::team {

struct PlannedFlight {
  planner::Polyline path;     ///< km, from where it is now
  double speedKmPerS = 0.25;  ///< flown at this speed along the whole path
  double startS = 0.0;        ///< when it sets off without a wait
};

struct TimingResolution {
  std::vector<double> delaysS;     ///< per UAV: the wait added before it sets off
  SeparationReport predicted;      ///< of the flights with their waits
  std::vector<size_t> unresolved;  ///< UAVs still in conflict with an earlier one at maxDelayS
  bool resolved() const { return predicted.conflicts.empty(); }
};

/// The flight's predicted track: waiting at its path's first point for `delayS`, then along
/// the path at its speed (straight between vertices: exact at a constant speed).
TimedTrack predictedTrack(const PlannedFlight& flight, double delayS);

/// Priority is index order: UAV 0 flies as planned; each next takes the least wait, in steps of
/// `stepS` up to `maxDelayS`, with which its track keeps `minSeparationKm` from every earlier
/// one's; where none does, it takes no wait and is listed as unresolved. A waiting UAV is taken
/// to be at its first point (its holding circle, of a radius much smaller than the
/// separation, is not modelled).
TimingResolution deconflictByTiming(const std::vector<PlannedFlight>& flights,
                                    double minSeparationKm, double stepS = 5.0,
                                    double maxDelayS = 600.0);

}  // namespace uav::team

#pragma once
/// Separation by a small change of path, where timing cannot keep two UAVs apart (docs/teams.md,
/// "Separation"): a UAV on its way steps aside around the point where it would come too close to
/// another, and a UAV with nothing to attack moves to a place clear of the others' ways. These
/// are the shapes; team::TeamWorld checks them against the kill zones and the predicted ways.
#include <vector>

#include "planner/geometry.h"

namespace uav::team {

/// A detour of `path` for a UAV at `position`, flown up to arc length `fromKm`: it passes the
/// point at arc length `atKm` at `offsetKm` to its `side` (+1 left of the direction of flight
/// there, -1 right), leaving the path 2 x offsetKm before that point (or where the UAV is) and
/// rejoining it 2 x offsetKm after (or at its end, which it keeps). Elsewhere it is the path.
planner::Polyline sidestepPath(const planner::Polyline& path, const planner::Vec2& position,
                               double fromKm, double atKm, int side, double offsetKm);

/// Places to move aside to: `directions` points evenly around `position` at each distance,
/// nearest distance first, starting with the direction `headingRad` (ahead) and going round
/// alternately left and right of it, so that the first acceptable one is the least turn away.
std::vector<planner::Vec2> asidePlaces(const planner::Vec2& position, double headingRad,
                                       const std::vector<double>& distancesKm, int directions);

}  // namespace uav::team

#pragma once
/// The UAV's first turn into a path: from its heading at the start, a turn at the turn limit
/// and a straight line onto the path a little way along it (Dubins' circle-then-tangent).
#include <functional>

#include "planner/geometry.h"

namespace uav::planner {

/// `path` with its beginning replaced by a turn that starts along `heading` (rad): an arc of
/// radius 1.1 / maxTurnPerKm (10 % inside the limit) then a tangent that meets the path at a
/// point where their directions agree within the limit. The join is sought at 2, 4, 8, ...
/// turn radii along the path, both turn directions, shortest first; `safe` vets each candidate
/// lead. Returns `path` unchanged when it already starts along the heading, when the heading is
/// NaN, or when no safe lead is found.
Polyline withLeadIn(const Polyline& path, double heading, double maxTurnPerKm,
                    const std::function<bool(const Polyline&)>& safe);

/// The sharpest turn the path asks for, rad/km: at every vertex, the curvature 1/rho of the
/// largest circle that flies the corner within its room (half of each side it shares with the
/// next corner, all of a side that ends the path): tan(turn / 2) / room. A polygon
/// circumscribed about a circle of radius R asks exactly 1/R.
double maxTurnPerKm(const Polyline& path);

}  // namespace uav::planner

#pragma once
/// "Inside the Voronoi diagram" (docs/paper-notes.md): the threats' convex hull, clipped to the
/// battlefield.
#include "planner/geometry.h"

namespace uav::planner {

/// Convex hull of points, counter-clockwise, collinear points dropped (Andrew's monotone chain).
Polyline convexHull(Polyline points);

/// True when p is inside or on the convex polygon `hull` (counter-clockwise). A hull of fewer
/// than three points has no inside: the threats then give no enclosed corridors.
bool insideConvex(const Polyline& hull, const Vec2& p);

}  // namespace uav::planner

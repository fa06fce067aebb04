#pragma once
/// The shortest way from u to v past one disc on a chosen side: the corridor graph's arcs inside
/// a power cell, whose only obstacle is the cell's own kill disc.
#include <optional>

#include "planner/geometry.h"

namespace uav::planner {

/// The shortest path from u to v that keeps the disc (centre, radius) on its left
/// (`discOnLeft`) or on its right: the segment uv when it passes the disc on that side without
/// touching it, otherwise tangent from u, arc around the circle, tangent to v. The arc is drawn
/// as a polygon circumscribed about the circle (every side touches the circle of `radius`, so
/// none cuts inside it), turning at most `maxArcStepRad` per vertex. Nullopt when u or v lies
/// inside the circle or the wrap would go round more than once.
std::optional<Polyline> detourPath(const Vec2& u, const Vec2& v, const Vec2& centre, double radius,
                                   bool discOnLeft, double maxArcStepRad);

}  // namespace uav::planner

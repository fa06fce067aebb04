#pragma once
/// The refined method: the path of least J (the paper's own cost, kill zones forbidden), not the
/// path of least roadmap cost. Corridor routes in several homotopy classes (corridor_graph.h),
/// each refined by continuous optimisation (path_optimiser.h); the cheapest wins.
#include "planner/geometry.h"
#include "planner/plan.h"

namespace uav::planner {

class Planner;

/// The refined plan from start to goal (docs/planner.md, "The refined method"). initialHeading
/// (rad, NaN = free) is met by a turn at the UAV's turn limit into the refined path.
Plan planRefined(const Planner& planner, const Vec2& start, const Vec2& goal,
                 double initialHeading);

}  // namespace uav::planner

#pragma once
/// The comparison's baselines as planning methods: grid A* ("grid") and OMPL's RRT*
/// ("rrtstar"), so a mission can be flown and watched with them. Neither models the UAV's
/// heading or turn limit (the sim's path follower flies their corners); RRT* runs an iteration
/// budget from a fixed seed, so it is deterministic.
#include "planner/geometry.h"
#include "planner/plan.h"

namespace uav::planner {

class Planner;

/// A* on a grid of planner.params().grid.cellKm cells.
Plan planGridMethod(const Planner& planner, const Vec2& start, const Vec2& goal);
/// RRT* with planner.params().rrtstar's iterations, seed and range.
Plan planRrtStarMethod(const Planner& planner, const Vec2& start, const Vec2& goal);

}  // namespace uav::planner

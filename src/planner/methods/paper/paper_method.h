#pragma once
/// The paper's method (Chen, Chen and Xu, section 3): APF connectors from the start to the
/// Voronoi roadmap and from the roadmap to the goal, Dijkstra along the weighted edges between.
#include "planner/geometry.h"
#include "planner/plan.h"

namespace uav::planner {

class Planner;

/// The paper's plan from start to goal (docs/planner.md, "Pipeline of one plan"). Where the
/// paper's own pipeline finds no plan, the completeness fallbacks of docs/planner.md run; they
/// never change a plan the pipeline finds.
Plan planPaper(const Planner& planner, const Vec2& start, const Vec2& goal, double heading);

/// The paper's pipeline alone, without the fallbacks: the method exactly as the paper has it.
Plan planPaperPipeline(const Planner& planner, const Vec2& start, const Vec2& goal, double heading);

}  // namespace uav::planner

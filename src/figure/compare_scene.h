#pragma once
/// The comparison figure: one leg planned by several methods, every path in its own colour and
/// line style over the threat field, the legend giving each method's J_fine, length and time.
#include <set>
#include <string>
#include <vector>

#include "figure/layers.h"
#include "planner/planner.h"
#include "render/scene.h"

namespace uav::figure {

/// One method's plan of the leg.
struct ComparedPlan {
  planner::Plan plan;       ///< with costFine (planner::addFineCost)
  double planningMs = 0.0;  ///< wall time of the plan, roadmap and corridor graph already built
};

struct CompareFigureOptions {
  std::set<Layer> hidden;  ///< layers not drawn (Planned hides every method's path)
  std::set<Layer> shown;   ///< optional layers drawn (Layer::Heat)
  /// Planning times in the legend. They differ from run to run; without them the figure is the
  /// same pixel for pixel on every run.
  bool timings = true;
  std::string title;  ///< empty: "NAME: TARGET planned by N methods, k = K"
  int widthPx = 1024, heightPx = 1024;
};

/// The figure of `plans` (each made by plan.method) from start to the goal of target `targetId`.
render::Scene compareScene(const planner::Planner& planner, const std::string& scenarioName,
                           const planner::Vec2& start, const planner::Vec2& goal,
                           const std::string& targetId, const std::vector<ComparedPlan>& plans,
                           const CompareFigureOptions& options);

}  // namespace uav::figure

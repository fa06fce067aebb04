// The method registry: one row per planning method (method_registry.h). A new method is a
// folder of its own under methods/ (its .cpp files are found by CMake) and one row here, with
// the declaration of its plan function (docs/planner.md, "Adding a method").
#include "planner/grid_cells.h"
#include "planner/method_registry.h"
#include "planner/methods/baseline/baseline_methods.h"
#include "planner/methods/paper/paper_method.h"
#include "planner/methods/refined/refined_method.h"
#include "planner/planner.h"

namespace uav::planner {
namespace {

using Line = FigureStyle::Line;

Plan paper(const Planner& p, const PlanRequest& r) {
  return planPaper(p, r.start, r.goal, r.headingRad);
}
Plan refined(const Planner& p, const PlanRequest& r) {
  return planRefined(p, r.start, r.goal, r.headingRad);
}
Plan grid(const Planner& p, const PlanRequest& r) {
  return planGridMethod(p, r.start, r.goal);
}
Plan rrtStar(const Planner& p, const PlanRequest& r) {
  return planRrtStarMethod(p, r.start, r.goal);
}

/// An explicit cell size must cut the battlefield into at most kMaxGridCells; a grid sized from
/// the field (cell_km 0) always fits.
std::optional<SettingsProblem> gridSettingsProblem(const PlannerParams& params,
                                                   const Rect& battlefield) {
  if (!(params.grid.cellKm > 0.0)) return std::nullopt;
  std::string why = gridCellProblem(battlefield, params.grid.cellKm);
  if (why.empty()) return std::nullopt;
  return SettingsProblem{"planner.grid.cell_km", std::move(why)};
}

// The first four rows are Method::Paper, Refined, Grid and RrtStar (method.h), in that order.
const MethodEntry kRows[] = {
    {"paper",
     "the paper's method: APF connectors joined by Dijkstra's route over the weighted Voronoi "
     "roadmap",
     "", paper, FigureStyle{0x0072B2, 2.0f, Line::Dashed, false}},
    {"refined",
     "least J: corridor routes over the power diagram of the kill discs, each refined by "
     "continuous optimisation",
     "planner.refined", refined, FigureStyle{0xD55E00, 2.8f, Line::Solid, true}},
    {"grid", "A* on an 8-connected grid of cells costed by the paper's rule (a baseline)",
     "planner.grid", grid, FigureStyle{0x009E73, 2.2f, Line::Dotted, false}, gridSettingsProblem},
    {"rrtstar",
     "OMPL's RRT* with a seeded sampler and an iteration budget, deterministic (a baseline)",
     "planner.rrtstar", rrtStar, FigureStyle{0xCC79A7, 1.5f, Line::Solid, false}},
};

}  // namespace

std::span<const MethodEntry> methodRegistry() {
  return kRows;
}

}  // namespace uav::planner

#include "planner/methods/baseline/baseline_methods.h"

#include <algorithm>
#include <cmath>

#include "planner/methods/baseline/grid_search.h"
#include "planner/methods/baseline/ompl_search.h"
#include "planner/planner.h"

namespace uav::planner {
namespace {

Plan wholePath(const Planner& planner, Polyline path, const CostParts& cost) {
  Plan plan;
  plan.k = planner.params().k;
  plan.parts = {PlanPart{PlanPart::Kind::Path, std::move(path), cost, std::nullopt}};
  finishPlan(planner.field(), plan, &planner.threatIndex());
  return plan;
}

}  // namespace

Plan planGridMethod(const Planner& planner, const Vec2& start, const Vec2& goal) {
  Plan plan;
  plan.k = planner.params().k;
  if (endsInKillZone(planner.field(), start, goal, plan)) return plan;
  const Rect& field = planner.field().battlefield;
  const double wanted = planner.params().grid.cellKm;
  const double cell = wanted > 0.0 ? wanted : defaultGridCell(field);
  if (const std::string why = gridCellProblem(field, cell); !why.empty()) {
    // Loaders and the command line refuse such a cell first (exit 2); a library caller that
    // passed one gets an answer, not 1e10 cells.
    plan.status = PlanStatus::NoSafePath;
    plan.reason = "grid A*: planner.grid.cell_km " + why;
    return plan;
  }
  const GridOptions options{cell, planner.costPieceLength(), true};
  GridResult r = planGrid(planner.field(), start, goal, plan.k, options);
  if (!r.found) {
    plan.status = PlanStatus::NoSafePath;
    plan.reason =
        "grid A* (" + std::to_string(r.nx) + " x " + std::to_string(r.ny) + " cells): " + r.reason;
    return plan;
  }
  return wholePath(planner, std::move(r.path), r.cost);
}

Plan planRrtStarMethod(const Planner& planner, const Vec2& start, const Vec2& goal) {
  Plan plan;
  plan.k = planner.params().k;
  if (endsInKillZone(planner.field(), start, goal, plan)) return plan;
  const RrtStarParams& p = planner.params().rrtstar;
  OmplOptions options;
  options.algorithm = OmplAlgorithm::RRTstar;
  options.samPieceKm = planner.costPieceLength();
  options.iterations = std::max<size_t>(p.iterations, 1);
  options.seed = p.seed;
  options.rangeKm = p.rangeKm;
  OmplResult r = planOmpl(planner.field(), start, goal, plan.k, options);
  if (!r.found) {
    plan.status = PlanStatus::NoSafePath;
    plan.reason = "RRT* found no exact solution in " + std::to_string(options.iterations) +
                  " iterations (OMPL: " + r.status + "); raise planner.rrtstar.iterations";
    return plan;
  }
  return wholePath(planner, std::move(r.path), r.cost);
}

}  // namespace uav::planner

#include "planner/refined_method.h"

#include <algorithm>
#include <cmath>

#include "planner/corridor_graph.h"
#include "planner/lead_in.h"
#include "planner/path_optimizer.h"
#include "planner/planner.h"

namespace uav::planner {
namespace {

/// The tolerance within which a start or goal counts as on a kill circle rather than in it.
double onCircleTolerance(const ThreatField& f) {
  return 1e-9 * std::max(1.0, f.battlefield.diagonal());
}

}  // namespace

Plan planRefined(const Planner& planner, const Vec2& start, const Vec2& goal,
                 double initialHeading) {
  Plan plan;
  plan.k = planner.params().k;
  const ThreatField& field = planner.field();
  const double tol = onCircleTolerance(field);
  if (field.radarMargin(start) < -tol) {
    plan.status = PlanStatus::StartInKillZone;
    plan.reason = "the start lies inside a radar's kill zone";
    return plan;
  }
  if (field.radarMargin(goal) < -tol) {
    plan.status = PlanStatus::GoalInKillZone;
    plan.reason = "the goal lies inside a radar's kill zone";
    return plan;
  }

  const CorridorGraph& corridors = planner.corridors();
  const RefinedParams& params = planner.params().refined;
  std::vector<CorridorRoute> routes =
      corridors.routes(start, goal, plan.k, std::max<size_t>(params.candidates, 1));
  if (routes.empty()) {
    plan.status = PlanStatus::NoSafePath;
    plan.reason = corridors.blocked(start, goal).reason;
    return plan;
  }

  // The straight line, where it is safe, is a class of its own and at k = 0 the answer.
  const PathOptimizer optimiser(field, corridors.density(), planner.threatIndex());
  const Polyline straight{start, goal};
  std::vector<Polyline> seeds;
  if (optimiser.safe(straight) && field.radarMargin(start) > 0.0 &&
      field.radarMargin(goal) > 0.0)
    seeds.push_back(straight);
  for (CorridorRoute& r : routes) seeds.push_back(std::move(r.path));

  // Every seed gets a coarse round (32 vertices); those within 5 % of the best coarse result, at
  // most three, are refined to the end. Refinement reorders the classes, which is why several
  // are seeded: on the paper scenario the fine J of a class differs from its coarse J by up to
  // 3.5 %, and the class that wins has been within 5 % after the coarse round in every case
  // measured (docs/planner.md).
  OptimiserSettings coarse;
  coarse.k = plan.k;
  coarse.marginKm = std::max(1e-4 * field.battlefield.diagonal(), 4.0 * corridors.clearanceKm());
  coarse.roundPoints = {32};
  OptimiserSettings fine = coarse;
  fine.roundPoints = {64, 128, 128};
  std::vector<OptimiserResult> rough;
  for (const Polyline& seed : seeds) rough.push_back(optimiser.optimise(seed, coarse));
  std::stable_sort(rough.begin(), rough.end(), [](const OptimiserResult& a, const OptimiserResult& b) {
    return a.objective < b.objective;
  });
  Polyline best = rough.front().path;
  double bestJ = INFINITY;
  for (size_t i = 0; i < rough.size() && i < 3; ++i) {
    if (rough[i].objective > 1.05 * rough.front().objective) break;
    const OptimiserResult r = optimiser.optimise(rough[i].path, fine);
    if (r.objective < bestJ) {
      bestJ = r.objective;
      best = r.path;
    }
  }

  const double turnPerKm = planner.params().apf.maxTurn / planner.params().apf.step;
  best = withLeadIn(best, initialHeading, turnPerKm,
                    [&](const Polyline& lead) { return optimiser.safe(lead); });

  // The method's own cost is the density integral it minimised; the yardstick (costFine) is
  // added by the caller (fine_cost.h), outside the planning time.
  const double piece = std::max(field.battlefield.diagonal() / 400.0, 1e-6);
  plan.parts = {PlanPart{PlanPart::Kind::Path, best, corridors.density().polyline(best, piece),
                         std::nullopt}};
  finishPlan(field, plan);
  return plan;
}

}  // namespace uav::planner

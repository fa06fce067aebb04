#include "planner/methods/refined/refined_method.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <thread>

#include "planner/corridor/corridor_graph.h"
#include "planner/methods/lead_in.h"
#include "planner/methods/refined/path_optimiser.h"
#include "planner/parallel_for.h"
#include "planner/planner.h"

namespace uav::planner {

Plan planRefined(const Planner& planner, const Vec2& start, const Vec2& goal,
                 double initialHeading) {
  Plan plan;
  plan.k = planner.params().k;
  const ThreatField& field = planner.field();
  if (endsInKillZone(field, start, goal, plan)) return plan;

  const CorridorGraph& corridors = planner.corridors();
  const RefinedParams& params = planner.params().refined;
  std::vector<CorridorRoute> routes = corridors.routes(
      start, goal, plan.k, std::max<size_t>(params.candidates, 1), params.classSlack);
  if (routes.empty()) {
    plan.status = PlanStatus::NoSafePath;
    plan.reason = corridors.blocked(start, goal).reason;
    return plan;
  }

  // The straight line, where it is safe, is a class of its own and at k = 0 the answer.
  const PathOptimiser optimiser(field, corridors.density(), planner.threatIndex());
  const Polyline straight{start, goal};
  std::vector<Polyline> seeds;
  if (optimiser.safe(straight) && field.radarMargin(start) > 0.0 && field.radarMargin(goal) > 0.0)
    seeds.push_back(straight);
  for (CorridorRoute& r : routes) seeds.push_back(std::move(r.path));

  // Every seed gets a coarse round (32 vertices); those within 5 % of the best coarse result, at
  // most three, a medium one (64); the best of those is refined to the end (128). Refinement
  // reorders the classes, which is why several are seeded, and a coarse round's J can be a few
  // per cent off its fine one (3.5 % on the paper scenario), hence the 5 %. The candidates are
  // independent: they are refined on the machine's cores, each into its own slot, so the result
  // does not depend on how many there are.
  OptimiserSettings coarse;
  coarse.k = plan.k;
  coarse.marginKm = std::max(1e-4 * field.battlefield.diagonal(), 4.0 * corridors.clearanceKm());
  coarse.roundPoints = {32};
  OptimiserSettings medium = coarse, fine = coarse;
  medium.roundPoints = {64};
  fine.roundPoints = {128, 128};
  std::vector<OptimiserResult> rough(seeds.size());
  parallelFor(seeds.size(), params.threads,
              [&](size_t i) { rough[i] = optimiser.optimise(seeds[i], coarse); });
  std::vector<size_t> order(rough.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return rough[a].objective < rough[b].objective; });
  std::vector<size_t> close;
  for (size_t i : order)
    if (close.size() < 3 && rough[i].objective <= 1.05 * rough[order.front()].objective)
      close.push_back(i);
  std::vector<OptimiserResult> mid(close.size());
  parallelFor(close.size(), params.threads,
              [&](size_t i) { mid[i] = optimiser.optimise(rough[close[i]].path, medium); });
  size_t winner = 0;
  for (size_t i = 1; i < mid.size(); ++i)
    if (mid[i].objective < mid[winner].objective) winner = i;
  Polyline best = optimiser.optimise(mid[winner].path, fine).path;

  const double turnPerKm = planner.params().apf.maxTurn / planner.params().apf.step;
  best = withLeadIn(best, initialHeading, turnPerKm,
                    [&](const Polyline& lead) { return optimiser.safe(lead); });

  // The method's own cost is the density integral it minimised; the yardstick (costFine) is
  // added by the caller (fine_cost.h), outside the planning time.
  const double piece = std::max(field.battlefield.diagonal() / 400.0, 1e-6);
  plan.parts = {PlanPart{PlanPart::Kind::Path, best, corridors.density().polyline(best, piece),
                         std::nullopt}};
  finishPlan(field, plan, &planner.threatIndex());
  return plan;
}

}  // namespace uav::planner

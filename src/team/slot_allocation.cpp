#include "team/slot_allocation.h"

#include <algorithm>
#include <cmath>

namespace uav::team {
namespace {

bool routeHasTarget(const std::vector<size_t>& route, const std::vector<int>& slotTarget, int t) {
  return std::any_of(route.begin(), route.end(), [&](size_t s) { return slotTarget[s] == t; });
}

/// Puts `slot` where it raises the objective least on a UAV without a slot of its target;
/// returns false when no UAV can take it.
bool insertCheapest(const LegCosts& costs, const std::vector<int>& slotTarget, Objective objective,
                    std::vector<std::vector<size_t>>& routes, size_t slot) {
  double best = INFINITY;
  size_t bestUav = 0, bestPlace = 0;
  for (size_t u = 0; u < routes.size(); ++u) {
    if (routeHasTarget(routes[u], slotTarget, slotTarget[slot])) continue;
    for (size_t place = 0; place <= routes[u].size(); ++place) {
      std::vector<size_t> tried = routes[u];
      tried.insert(tried.begin() + static_cast<std::ptrdiff_t>(place), slot);
      std::vector<std::vector<size_t>> all = routes;
      all[u] = std::move(tried);
      const double value = evaluate(costs, objective, all);
      if (value < best) {
        best = value;
        bestUav = u;
        bestPlace = place;
      }
    }
  }
  if (!std::isfinite(best)) return false;
  routes[bestUav].insert(routes[bestUav].begin() + static_cast<std::ptrdiff_t>(bestPlace), slot);
  return true;
}

}  // namespace

SlotAllocation allocateSlots(const LegCosts& costs, const std::vector<int>& slotTarget,
                             Objective objective, AllocationMethod method) {
  SlotAllocation out;
  const bool exact = method == AllocationMethod::Exact
                         ? costs.targets() <= kExactMaxTargets
                         : method == AllocationMethod::Auto && costs.targets() <= kAutoExactTargets;
  out.method = exact ? "exact" : "fast";
  out.allocation = exact ? allocateExact(costs, objective) : allocateFast(costs, objective);
  Allocation& a = out.allocation;

  // The repair: a UAV keeps the first of a target's slots; the later ones are taken out.
  std::vector<size_t> moved;
  for (std::vector<size_t>& route : a.routes) {
    std::vector<size_t> kept;
    for (size_t s : route) {
      if (routeHasTarget(kept, slotTarget, slotTarget[s])) {
        moved.push_back(s);
      } else {
        kept.push_back(s);
      }
    }
    route = std::move(kept);
  }
  for (size_t s : moved)
    if (!insertCheapest(costs, slotTarget, objective, a.routes, s)) a.unassigned.push_back(s);
  std::sort(a.unassigned.begin(), a.unassigned.end());
  a.value = evaluate(costs, objective, a.routes);
  return out;
}

}  // namespace uav::team

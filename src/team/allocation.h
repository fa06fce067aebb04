#pragma once
/// Which UAV attacks which targets, in which order: the team's allocation problem on costs the
/// planner gives (docs/teams.md). Pure: numbers in, routes out; knows nothing of the field.
#include <cstddef>
#include <string_view>
#include <vector>

namespace uav::team {

/// What a team minimises.
enum class Objective {
  TotalCost,  ///< the sum of every leg's cost (the paper's J summed over the team)
  Makespan,   ///< the largest of the UAVs' route costs (with times as costs: the last hit)
};

std::string_view toString(Objective o);

/// Leg costs for every UAV: leg(u, from, to) is UAV u's cost from `from` to target `to`, where
/// `from` is kStart (its start) or a target. Infinite where the leg cannot be flown. Costs are
/// per UAV because UAVs differ (their start, their speed when costs are times).
class LegCosts {
 public:
  static constexpr size_t kStart = static_cast<size_t>(-1);

  LegCosts(size_t uavs, size_t targets);
  size_t uavs() const { return uavs_; }
  size_t targets() const { return targets_; }
  double leg(size_t u, size_t from, size_t to) const { return cost_[index(u, from, to)]; }
  void setLeg(size_t u, size_t from, size_t to, double cost) { cost_[index(u, from, to)] = cost; }

 private:
  size_t index(size_t u, size_t from, size_t to) const {
    return (u * (targets_ + 1) + (from == kStart ? 0 : from + 1)) * targets_ + to;
  }
  size_t uavs_, targets_;
  std::vector<double> cost_;
};

/// An answer: each UAV's targets in the order it attacks them. Targets no UAV can reach are in
/// `unassigned`; an allocation serves as many targets as can be served, then minimises.
struct Allocation {
  std::vector<std::vector<size_t>> routes;  ///< per UAV, target indices in attack order
  std::vector<size_t> unassigned;           ///< ascending
  double value = 0.0;                       ///< the objective of the routes
};

/// The cost of UAV u flying `route` from its start (infinite when a leg cannot be flown).
double routeCost(const LegCosts& costs, size_t u, const std::vector<size_t>& route);

/// The objective of `routes` (infinite when a leg cannot be flown).
double evaluate(const LegCosts& costs, Objective objective,
                const std::vector<std::vector<size_t>>& routes);

/// The optimal allocation: dynamic programming over subsets of targets (the cheapest path of
/// each UAV through each subset, then the best split of the targets among the UAVs), exact for
/// both objectives. Time about uavs x 3^targets: kExactMaxTargets at most.
Allocation allocateExact(const LegCosts& costs, Objective objective);
inline constexpr size_t kExactMaxTargets = 12;

/// A good allocation fast: cheapest insertion (each step the target, UAV and place whose
/// insertion raises the objective least), then local search (a target moved to another place
/// or UAV, two targets swapped, a stretch of a route reversed, two UAVs trading the tails of
/// their routes) until no move improves it, then 200 rounds of ruin and recreate (two to half
/// of the targets taken out at random, seeded, and put back cheapest first; kept when better)
/// and local search again. No guarantee of optimality; bench_team measures the gap.
Allocation allocateFast(const LegCosts& costs, Objective objective);

/// allocateExact where it is quick (targets <= kAutoExactTargets), else allocateFast.
Allocation allocate(const LegCosts& costs, Objective objective);
inline constexpr size_t kAutoExactTargets = 10;

}  // namespace uav::team

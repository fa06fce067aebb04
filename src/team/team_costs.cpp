#include "team/team_costs.h"

#include "planner/leg_costs.h"
#include "planner/planner.h"

namespace uav::team {

LegCosts teamLegCosts(const planner::Planner& planner, const std::vector<TeamMember>& team,
                      const std::vector<planner::Vec2>& targets, Objective objective) {
  // Points: the targets first, then each UAV's start; one estimate matrix for all of them.
  std::vector<planner::Vec2> points = targets;
  for (const TeamMember& m : team) points.push_back(m.start);
  const auto legs = planner::legEstimates(planner, points);
  const size_t n = targets.size();
  auto value = [&](const planner::LegEstimate& e, const TeamMember& m) {
    return objective == Objective::TotalCost ? e.cost : e.lengthKm / m.speedKmPerS;
  };
  LegCosts out(team.size(), n);
  for (size_t u = 0; u < team.size(); ++u)
    for (size_t to = 0; to < n; ++to) {
      out.setLeg(u, LegCosts::kStart, to, value(legs[n + u][to], team[u]));
      for (size_t from = 0; from < n; ++from)
        if (from != to) out.setLeg(u, from, to, value(legs[from][to], team[u]));
    }
  return out;
}

}  // namespace uav::team

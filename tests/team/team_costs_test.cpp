// Allocation on costs from the planner (team_costs.h): the paper's field, seeded teams and
// targets, the exact method against exhaustive enumeration.
#include "team/team_costs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planner/leg_costs.h"
#include "planner/planner.h"
#include "sanitized.h"
#include "scenario/scenario.h"
#include "team/seeded_costs.h"

namespace uav::team {
namespace {

using planner::Vec2;

const sim::Scenario& paper() {
  static const sim::Scenario sc = sim::loadScenario("scenarios/paper-fig4.json");
  return sc;
}

const planner::Planner& paperPlanner() {
  static const planner::Planner p(paper().threats, paper().planner);
  return p;
}

/// Seeded points of the paper's field outside every kill zone.
std::vector<Vec2> freePoints(std::mt19937& rng, size_t count) {
  std::vector<Vec2> out;
  while (out.size() < count) {
    const Vec2 p(4000.0 * (rng() / 4294967296.0), 4000.0 * (rng() / 4294967296.0));
    if (paper().threats.radarMargin(p) > 0.0) out.push_back(p);
  }
  return out;
}

using test::bestByEnumeration;

TEST(TeamCosts, ExactAllocationOnThePlannersCostsEqualsEnumerationOnTwoHundredTeams) {
  std::mt19937 rng(2026);
  const int cases = volumeCases(200);
  for (int i = 0; i < cases; ++i) {
    const size_t uavs = 1 + i % 3, targets = 1 + (i / 3) % 6;
    std::vector<TeamMember> team;
    for (const Vec2& p : freePoints(rng, uavs)) team.push_back({p, 0.15 + 0.2 * (rng() % 3)});
    const std::vector<Vec2> goals = freePoints(rng, targets);
    for (Objective o : {Objective::TotalCost, Objective::Makespan}) {
      const LegCosts c = teamLegCosts(paperPlanner(), team, goals, o);
      const Allocation exact = allocateExact(c, o);
      const double best = bestByEnumeration(c, o);
      ASSERT_TRUE(std::isfinite(best)) << i;
      EXPECT_TRUE(exact.unassigned.empty()) << i;
      EXPECT_NEAR(exact.value, best, 1e-9 * best) << i << " " << toString(o);
    }
  }
}

TEST(TeamCosts, TotalCostIsTheEstimatedJAndMakespanTheFlightTime) {
  const std::vector<Vec2> goals{paper().targets[0].position, paper().targets[1].position};
  const std::vector<TeamMember> team{{paper().uav.start, 0.25}, {paper().uav.start, 0.5}};
  const auto legs = planner::legEstimates(paperPlanner(), {goals[0], goals[1], team[0].start});
  const LegCosts j = teamLegCosts(paperPlanner(), team, goals, Objective::TotalCost);
  const LegCosts t = teamLegCosts(paperPlanner(), team, goals, Objective::Makespan);
  for (size_t u = 0; u < 2; ++u) {
    EXPECT_DOUBLE_EQ(j.leg(u, LegCosts::kStart, 0), legs[2][0].cost);
    EXPECT_DOUBLE_EQ(j.leg(u, 0, 1), legs[0][1].cost);
    EXPECT_DOUBLE_EQ(t.leg(u, LegCosts::kStart, 1), legs[2][1].lengthKm / team[u].speedKmPerS);
  }
  // The faster UAV's legs take half the time.
  EXPECT_DOUBLE_EQ(t.leg(1, 1, 0), 0.5 * t.leg(0, 1, 0));
}

}  // namespace
}  // namespace uav::team

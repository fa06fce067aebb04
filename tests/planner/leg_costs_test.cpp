// Leg costs for the team's allocation (leg_costs.h): one roadmap search per point, close to the
// plans the method then makes.
#include "planner/leg_costs.h"

#include <gtest/gtest.h>

#include <cmath>

#include "planner/planner.h"
#include "scenario/scenario.h"

namespace uav::planner {
namespace {

TEST(LegCosts, AreNearThePaperPlansBetweenTheStartAndTheTargetsBothWays) {
  const sim::Scenario sc = sim::loadScenario("scenarios/paper-fig4.json");
  const Planner planner(sc.threats, sc.planner);
  std::vector<Vec2> points{sc.uav.start};
  for (const sim::TargetSpec& t : sc.targets) points.push_back(t.position);
  const auto costs = legCosts(planner, points);
  ASSERT_EQ(costs.size(), points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(costs[i][i], 0.0);
    for (size_t j = 0; j < points.size(); ++j) {
      if (i == j) continue;
      const Plan plan = planner.plan({points[i], points[j]});
      ASSERT_TRUE(plan.found());
      ASSERT_TRUE(std::isfinite(costs[i][j]));
      // The estimate may fly the straight segment the paper's method never takes (lower) and
      // joins the roadmap straight where the method walks its APF (either way): on this field
      // it lies from 21 % below the plan to 2 % above (measured), and the allocation only
      // ranks legs by it.
      EXPECT_GE(costs[i][j], 0.75 * plan.total) << i << " -> " << j;
      EXPECT_LE(costs[i][j], 1.05 * plan.total) << i << " -> " << j;
      // The roadmap and its joins are the same both ways.
      EXPECT_NEAR(costs[i][j], costs[j][i], 1e-9 * costs[i][j]);
    }
  }
}

TEST(LegCosts, APointInsideAKillZoneCanNeitherBeLeftNorReached) {
  const sim::Scenario sc = sim::loadScenario("scenarios/paper-fig4.json");
  const Planner planner(sc.threats, sc.planner);
  const Vec2 inside = sc.threats.radars[0].position;
  const auto costs = legCosts(planner, {sc.uav.start, inside, sc.targets[0].position});
  EXPECT_TRUE(std::isinf(costs[0][1]) && std::isinf(costs[1][0]));
  EXPECT_TRUE(std::isinf(costs[1][2]) && std::isinf(costs[2][1]));
  EXPECT_TRUE(std::isfinite(costs[0][2]) && std::isfinite(costs[2][0]));
  EXPECT_EQ(costs[1][1], 0.0);
}

}  // namespace
}  // namespace uav::planner

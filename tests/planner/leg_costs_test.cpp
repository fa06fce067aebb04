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
  const auto legs = legEstimates(planner, points);
  ASSERT_EQ(legs.size(), points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(legs[i][i].cost, 0.0);
    EXPECT_EQ(legs[i][i].lengthKm, 0.0);
    for (size_t j = 0; j < points.size(); ++j) {
      if (i == j) continue;
      const Plan plan = planner.plan({points[i], points[j]});
      ASSERT_TRUE(plan.found());
      const double cost = legs[i][j].cost, length = legs[i][j].lengthKm;
      ASSERT_TRUE(std::isfinite(cost));
      // The way's length: at least the straight distance, and about the plan's.
      EXPECT_GE(length, (points[j] - points[i]).norm() * (1 - 1e-12));
      EXPECT_LE(length, 1.05 * plan.length()) << i << " -> " << j;
      // The estimate may fly the straight segment the paper's method never takes (lower) and
      // joins the roadmap straight where the method walks its APF (either way): on this field
      // it lies from 21 % below the plan to 2 % above (measured), and the allocation only
      // ranks legs by it.
      EXPECT_GE(cost, 0.75 * plan.total) << i << " -> " << j;
      EXPECT_LE(cost, 1.05 * plan.total) << i << " -> " << j;
      // The roadmap and its joins are the same both ways.
      EXPECT_NEAR(cost, legs[j][i].cost, 1e-9 * cost);
    }
  }
}

TEST(LegCosts, APointInsideAKillZoneCanNeitherBeLeftNorReached) {
  const sim::Scenario sc = sim::loadScenario("scenarios/paper-fig4.json");
  const Planner planner(sc.threats, sc.planner);
  const Vec2 inside = sc.threats.radars[0].position;
  const auto legs = legEstimates(planner, {sc.uav.start, inside, sc.targets[0].position});
  EXPECT_TRUE(std::isinf(legs[0][1].cost) && std::isinf(legs[1][0].cost));
  EXPECT_TRUE(std::isinf(legs[1][2].cost) && std::isinf(legs[2][1].cost));
  EXPECT_TRUE(std::isfinite(legs[0][2].cost) && std::isfinite(legs[2][0].cost));
  EXPECT_EQ(legs[1][1].cost, 0.0);
}

}  // namespace
}  // namespace uav::planner

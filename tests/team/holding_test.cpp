// Where holding circles go (holding.h): the cheapest safe place along the path.
#include "team/holding.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "planner/fine_cost.h"
#include "planner/planner.h"
#include "planner/threat_index.h"
#include "scenario/scenario.h"

namespace uav::team {
namespace {

using planner::Vec2;

TEST(Holding, TheCircleGoesWhereItCostsLeastAndKeepsOutOfEveryKillZone) {
  const sim::Scenario sc = sim::loadScenario("scenarios/paper-fig4.json");
  const planner::Planner planner(sc.threats, sc.planner);
  const planner::Plan plan = planner.plan({sc.uav.start, sc.targets[0].position});
  ASSERT_TRUE(plan.found());
  const double radius = 20.0;
  const auto place = cheapestHoldingPlace(planner, plan.path, radius, 25.0);
  ASSERT_TRUE(place);
  EXPECT_TRUE(planner::flyable(sc.threats.battlefield, planner.threatIndex(), place->circle));
  EXPECT_NEAR((place->circle.front() - place->centre).norm(), radius, 1e-9);
  EXPECT_EQ(place->circle.front(), place->circle.back());
  // Its cost is the yardstick's, and no other place tried (every 25 km, both sides) is cheaper:
  // checked here with circles drawn independently, 360 chords each.
  const double mine =
      planner::fineCost(planner.costModel(), place->circle, planner.costPieceLength())
          .weighted(planner.params().k);
  EXPECT_DOUBLE_EQ(place->cost, mine);
  double walked = 0.0;
  int tried = 0;
  for (size_t i = 0; i + 1 < plan.path.size(); ++i) {
    const Vec2 a = plan.path[i], b = plan.path[i + 1];
    const double length = (b - a).norm();
    if (length <= 0) continue;
    const Vec2 dir = (b - a) / length, normal(-dir.y(), dir.x());
    for (double s = std::ceil(walked / 25.0) * 25.0 - walked; s < length; s += 25.0)
      for (int side : {1, -1}) {
        const Vec2 p = a + s * dir, c = p + side * radius * normal;
        planner::Polyline circle;
        for (int j = 0; j <= 360; ++j) {
          const double t =
              std::atan2(p.y() - c.y(), p.x() - c.x()) + side * 2 * std::numbers::pi * j / 360;
          circle.push_back(c + radius * Vec2(std::cos(t), std::sin(t)));
        }
        if (!planner::flyable(sc.threats.battlefield, planner.threatIndex(), circle)) continue;
        ++tried;
        const double cost =
            planner::fineCost(planner.costModel(), circle, planner.costPieceLength())
                .weighted(planner.params().k);
        EXPECT_GE(cost, place->cost * (1 - 1e-3)) << "at " << walked + s << " km, side " << side;
      }
    walked += length;
  }
  EXPECT_GT(tried, 50);
}

TEST(Holding, NoPlaceWhenEveryCircleWouldCrossAKillZoneOrLeaveTheField) {
  const sim::Scenario sc = sim::loadScenario("scenarios/paper-fig4.json");
  const planner::Planner planner(sc.threats, sc.planner);
  // A short path hugging the border: a circle of 3,000 km fits nowhere.
  EXPECT_FALSE(cheapestHoldingPlace(planner, {{10, 10}, {60, 10}}, 3000.0));
  EXPECT_FALSE(cheapestHoldingPlace(planner, {{10, 10}}, 5.0));
}

}  // namespace
}  // namespace uav::team

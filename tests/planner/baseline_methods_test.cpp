// The comparison's baselines as planning methods: grid A* and RRT*, behind the same seam.
#include "planner/methods/baseline/baseline_methods.h"

#include <gtest/gtest.h>

#include "planner/methods/baseline/ompl_search.h"
#include "planner/planner.h"
#include "random_field.h"
#include "scenario/scenario.h"

namespace uav::planner {
namespace {

void expectSafePlan(const ThreatField& f, const Plan& plan, const Vec2& s, const Vec2& g) {
  ASSERT_EQ(plan.status, PlanStatus::Found) << plan.reason;
  EXPECT_EQ(plan.path.front(), s);
  EXPECT_EQ(plan.path.back(), g);
  EXPECT_GT(clearMargin(f, plan.path), 0.0);
  ASSERT_EQ(plan.parts.size(), 1u);
  EXPECT_EQ(plan.parts[0].kind, PlanPart::Kind::Path);
  EXPECT_NEAR(plan.total, plan.cost.weighted(plan.k), 1e-9 * plan.total);
}

TEST(BaselineMethods, GridAndRrtStarPlanThePaperLegsSafely) {
  sim::Scenario sc = sim::loadScenario("scenarios/paper-fig4.json");
  for (Method m : {Method::Grid, Method::RrtStar}) {
    sc.planner.method = m;
    const Planner planner(sc.threats, sc.planner);
    for (const sim::TargetSpec& t : sc.targets) {
      const Plan plan = planner.plan({sc.uav.start, t.position, sc.uav.headingRad});
      EXPECT_EQ(plan.method, m);
      expectSafePlan(planner.field(), plan, sc.uav.start, t.position);
    }
  }
}

// An iteration budget and seeded RNGs: the same request gives the same path, whatever OMPL
// planned before in the process, and another seed gives another path.
TEST(BaselineMethods, RrtStarIsDeterministicForASeed) {
  const ThreatField f = testing::randomField(3, 12, 3);
  PlannerParams p;
  p.method = Method::RrtStar;
  p.rrtstar.iterations = 1500;
  const Planner planner(f, p);
  const Vec2 s{10, 10}, g{990, 985};
  const Plan first = planner.plan({s, g});
  expectSafePlan(f, first, s, g);
  // Something else in between that draws from OMPL's global stream.
  OmplOptions timed;
  timed.timeBudget = 0.02;
  (void)planOmpl(f, s, {500, 990}, 0.5, timed);
  const Plan again = Planner(f, p).plan({s, g});
  EXPECT_EQ(first.path, again.path);
  p.rrtstar.seed = 2;
  const Plan other = Planner(f, p).plan({s, g});
  expectSafePlan(f, other, s, g);
  EXPECT_NE(first.path, other.path);
}

TEST(BaselineMethods, ReportEndsInKillZonesAndFailuresByName) {
  ThreatField f;
  f.battlefield = Rect{{0, 0}, {100, 100}};
  f.radars = {{"R1", {50, 50}, 20, 1e6}};
  for (Method m : {Method::Grid, Method::RrtStar}) {
    PlannerParams p;
    p.method = m;
    const Planner planner(f, p);
    EXPECT_EQ(planner.plan({{50, 45}, {90, 90}}).status, PlanStatus::StartInKillZone);
    EXPECT_EQ(planner.plan({{5, 5}, {50, 55}}).status, PlanStatus::GoalInKillZone);
  }
  PlannerParams p;
  p.method = Method::RrtStar;
  p.rrtstar.iterations = 1;
  const Plan plan = Planner(f, p).plan({{5, 5}, {95, 95}});
  EXPECT_EQ(plan.status, PlanStatus::NoSafePath);
  EXPECT_NE(plan.reason.find("raise planner.rrtstar.iterations"), std::string::npos) << plan.reason;
}

}  // namespace
}  // namespace uav::planner

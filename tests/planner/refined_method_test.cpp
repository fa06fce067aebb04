#include "planner/methods/refined/refined_method.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "planner/fine_cost.h"
#include "planner/methods/lead_in.h"
#include "planner/planner.h"
#include "random_field.h"
#include "scenario/scenario.h"
#include "tangent_graph.h"

namespace uav::planner {
namespace {

void expectSafePlan(const ThreatField& f, const Plan& plan, const Vec2& s, const Vec2& g) {
  ASSERT_EQ(plan.status, PlanStatus::Found) << plan.reason;
  ASSERT_GE(plan.path.size(), 2u);
  EXPECT_EQ(plan.path.front(), s);
  EXPECT_EQ(plan.path.back(), g);
  EXPECT_GT(clearMargin(f, plan.path), 0.0);
  for (const Vec2& p : plan.path) EXPECT_TRUE(f.battlefield.contains(p));
}

Plan refined(const ThreatField& f, double k, const Vec2& s, const Vec2& g, double heading = NAN) {
  PlannerParams p;
  p.k = k;
  p.method = Method::Refined;
  return Planner(f, p).plan({s, g, heading});
}

// Ten radars well away from the diagonal: the straight line is clear by 265 km or more.
ThreatField clearDiagonal() {
  ThreatField f;
  f.battlefield = Rect{{0, 0}, {4000, 4000}};
  for (int i = 0; i < 10; ++i) {
    const double t = 500.0 + 300.0 * i;
    const double side = i % 2 == 0 ? 1.0 : -1.0;
    const double off = 365.0 + 40.0 * (i % 3);  // centre offset from the diagonal, km
    const Vec2 c = Vec2(t, t) + side * off * Vec2(-1, 1).normalized();
    f.radars.push_back({"R" + std::to_string(i + 1), c, 100.0, 1e10});
  }
  return f;
}

TEST(RefinedMethod, AtKZeroTheStraightLineWhereItIsSafe) {
  const ThreatField f = clearDiagonal();
  const Vec2 s{200, 200}, g{3800, 3800};
  ASSERT_GE(f.radarMargin(s, g), 264.9);
  const Plan plan = refined(f, 0.0, s, g);
  expectSafePlan(f, plan, s, g);
  EXPECT_LE(plan.length(), (g - s).norm() * 1.001);

  PlannerParams paper;
  paper.k = 0.0;
  const Plan p = Planner(f, paper).plan({s, g});
  ASSERT_TRUE(p.found());
  EXPECT_GT(p.length(), (g - s).norm() * 1.02) << "the paper's route keeps to Voronoi edges";
}

// At k = 0 J is the length: the refined plan against the exact shortest safe path (tangent
// visibility graph). The refined path keeps a band of 1e-4 of the field's diagonal from every
// circle, which costs it a little length where it wraps one.
TEST(RefinedMethod, AtKZeroWithinThreeTenthsOfAPercentOfTheExactShortestPath) {
  int compared = 0;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    const ThreatField f =
        testing::randomField(seed, 8 + static_cast<int>(seed % 6), 0, 1000.0, 40.0, 110.0);
    std::mt19937_64 rng(100 + seed);
    const Vec2 s = testing::randomFreePoint(f, rng), g = testing::randomFreePoint(f, rng);
    const double exact = testing::shortestSafeLength(f, s, g);
    const Plan plan = refined(f, 0.0, s, g);
    if (!std::isfinite(exact)) {
      EXPECT_FALSE(plan.found()) << "seed " << seed;
      continue;
    }
    expectSafePlan(f, plan, s, g);
    EXPECT_GE(plan.length(), exact * (1.0 - 1e-9)) << "seed " << seed;
    EXPECT_LE(plan.length(), exact * 1.003) << "seed " << seed;
    ++compared;
  }
  EXPECT_GE(compared, 8);
}

// The issue's case: on 100 random radars at k = 0 the paper's plan was 14-17 % longer than the
// shortest safe path. The refined plan against the exact one (tangent visibility graph), on
// fields at one kill-zone coverage (a third of the field), diagonal legs across them.
TEST(RefinedMethod, AtKZeroOnAHundredRadarsWithinThreeTenthsOfAPercentOfTheShortest) {
  for (uint64_t seed : {21, 22, 23}) {
    const double r = 40.0 * std::sqrt(1000.0 / 100.0) / 4.0;  // a 1000 km field: a quarter
    ThreatField f = testing::randomField(seed, 100, 0, 1000.0, 0.6 * r, 1.4 * r);
    const Vec2 s{5, 5}, g{995, 995};
    std::erase_if(f.radars, [&](const Radar& rd) {
      return (rd.position - s).norm() < rd.killRadius + 5 ||
             (rd.position - g).norm() < rd.killRadius + 5;
    });
    const double exact = testing::shortestSafeLength(f, s, g);
    ASSERT_TRUE(std::isfinite(exact)) << "seed " << seed;
    const Plan plan = refined(f, 0.0, s, g);
    expectSafePlan(f, plan, s, g);
    EXPECT_LE(plan.length(), exact * 1.003) << "seed " << seed;
    PlannerParams paper;
    paper.k = 0.0;
    const Plan p = Planner(f, paper).plan({s, g});
    if (p.found()) {
      EXPECT_GT(p.length(), plan.length()) << "seed " << seed;
    }
  }
}

TEST(RefinedMethod, CheaperThanThePaperMethodOnEveryPaperLegAndWeight) {
  sim::Scenario sc = sim::loadScenario("scenarios/paper-fig4.json");
  for (double k : {0.0, 0.5, 1.0}) {
    sc.planner.k = k;
    const Planner planner(sc.threats, sc.planner);
    for (const sim::TargetSpec& t : sc.targets) {
      Plan paper = planner.plan(Method::Paper, {sc.uav.start, t.position, sc.uav.headingRad});
      Plan mine = planner.plan(Method::Refined, {sc.uav.start, t.position, sc.uav.headingRad});
      expectSafePlan(planner.field(), mine, sc.uav.start, t.position);
      addFineCost(planner.field(), planner.costPieceLength(), paper);
      addFineCost(planner.field(), planner.costPieceLength(), mine);
      ASSERT_TRUE(paper.costFine && mine.costFine);
      EXPECT_LT(mine.costFine->weighted(k), 0.97 * paper.costFine->weighted(k))
          << t.id << " k = " << k;
      // The method's own cost is the density integral: the yardstick to 0.5 %.
      EXPECT_NEAR(mine.total, mine.costFine->weighted(k), 5e-3 * mine.total);
      EXPECT_EQ(mine.method, Method::Refined);
    }
  }
}

TEST(RefinedMethod, SafeDeterministicAndWithinTheTurnLimitFromAnyHeading) {
  for (uint64_t seed = 1; seed <= 15; ++seed) {
    const ThreatField f = testing::randomField(seed, 15, 4);
    std::mt19937_64 rng(seed);
    const Vec2 s = testing::randomFreePoint(f, rng), g = testing::randomFreePoint(f, rng);
    const double heading =
        -std::numbers::pi + 2 * std::numbers::pi * ((rng() >> 11) / 9007199254740992.0);
    PlannerParams p;
    p.method = Method::Refined;
    const Planner planner(f, p);
    const Plan a = planner.plan({s, g, heading});
    if (!a.found()) continue;
    expectSafePlan(f, a, s, g);
    const Vec2 d = a.path[1] - a.path[0];
    EXPECT_NEAR(wrapAngle(std::atan2(d.y(), d.x()) - heading), 0.0, 1e-6) << "seed " << seed;
    EXPECT_LE(maxTurnPerKm(a.path), p.apf.maxTurn / p.apf.step * (1 + 1e-9)) << "seed " << seed;
    const Plan b = Planner(f, p).plan({s, g, heading});
    EXPECT_EQ(a.path, b.path) << "the same request gives the same path, bit for bit";
  }
}

TEST(RefinedMethod, PlansFromAndToPointsOnAKillCircle) {
  ThreatField f;
  f.battlefield = Rect{{0, 0}, {4000, 4000}};
  f.radars = {{"R1", {2000, 2000}, 300, 1e10}, {"R2", {1000, 3000}, 150, 1e10}};
  const Vec2 s = Vec2(2000, 2000) + 300.0 * Vec2(-1, -1).normalized();
  const Vec2 g = Vec2(1000, 3000) + 150.0 * Vec2(1, 0);
  for (double k : {0.0, 0.5, 1.0}) {
    const Plan plan = refined(f, k, s, g);
    expectSafePlan(f, plan, s, g);
  }
}

// Fields of 1 km and of 2,000,000 km across, the threats scaled with them: steps and bands
// scale with the field.
TEST(RefinedMethod, WorksOnFieldsFromOneKmToTwoMillionKmAcross) {
  for (double size : {1.0, 2.0e6}) {
    const double scale = size / 1000.0;
    ThreatField f = testing::randomField(4, 12, 3, size, 20.0 * scale, 60.0 * scale);
    for (Radar& r : f.radars) r.gain *= std::pow(scale, 4);
    for (SamSite& m : f.sams) m.range *= scale;
    const Vec2 s = Vec2(0.01, 0.01) * size, g = Vec2(0.99, 0.98) * size;
    ASSERT_GT(f.radarMargin(s), 0.0);
    ASSERT_GT(f.radarMargin(g), 0.0);
    for (double k : {0.0, 0.5, 1.0}) {
      const Plan plan = refined(f, k, s, g);
      expectSafePlan(f, plan, s, g);
    }
  }
}

TEST(RefinedMethod, SaysWhatEnclosesAnUnreachableGoal) {
  ThreatField f;
  f.battlefield = Rect{{0, 0}, {1000, 1000}};
  // Six radars in a ring whose kill zones overlap round the goal.
  for (int i = 0; i < 6; ++i) {
    const double a = i * std::numbers::pi / 3;
    f.radars.push_back({"R" + std::to_string(i + 1),
                        Vec2(600, 600) + 150.0 * Vec2(std::cos(a), std::sin(a)), 90.0, 1e9});
  }
  const Plan plan = refined(f, 0.5, {100, 100}, {600, 600});
  EXPECT_EQ(plan.status, PlanStatus::NoSafePath);
  EXPECT_NE(plan.reason.find("the goal is enclosed by the kill zones of R1, R2, R3, R4, R5, R6"),
            std::string::npos)
      << plan.reason;
}

}  // namespace
}  // namespace uav::planner

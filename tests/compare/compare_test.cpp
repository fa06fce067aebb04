// The comparison baselines are right, not only running: grid A* is exact (equals Dijkstra),
// every baseline path keeps out of the kill zones, the common yardstick is the planner's own.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "compare/evaluate.h"
#include "compare/fields.h"
#include "planner/methods/baseline/grid_search.h"
#include "planner/methods/baseline/ompl_search.h"
#include "planner/planner.h"
#include "scenario/scenario.h"

namespace uav::compare {
namespace {

using planner::GridOptions;
using planner::GridResult;
using planner::initOmpl;
using planner::OmplAlgorithm;
using planner::OmplOptions;
using planner::OmplResult;
using planner::planGrid;
using planner::Planner;
using planner::planOmpl;

const sim::Scenario& paper() {
  static const sim::Scenario sc = sim::loadScenario(UAVSIM_SOURCE_DIR "/scenarios/paper-fig4.json");
  return sc;
}

/// Every move of a baseline path keeps out of every kill zone, and the path joins start to goal.
void expectSafePath(const ThreatField& field, const Polyline& path, const Vec2& start,
                    const Vec2& goal) {
  ASSERT_GE(path.size(), 2u);
  EXPECT_EQ(path.front(), start);
  EXPECT_EQ(path.back(), goal);
  for (size_t i = 1; i < path.size(); ++i) {
    EXPECT_GT(field.radarMargin(path[i - 1], path[i]), 0.0) << "move " << i;
    EXPECT_TRUE(field.battlefield.contains(path[i]));
  }
}

TEST(CompareGrid, AStarEqualsDijkstraOnRandomFields) {
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    const Problem p = randomProblem(seed, 10, 3, 1000.0);
    for (double k : {0.0, 0.5, 1.0}) {
      for (double cell : {50.0, 25.0}) {
        SCOPED_TRACE(testing::Message() << "seed " << seed << " k " << k << " cell " << cell);
        const GridOptions astar{cell, 40.0, true}, plain{cell, 40.0, false};
        const GridResult a = planGrid(p.field, p.start, p.goal, k, astar);
        const GridResult d = planGrid(p.field, p.start, p.goal, k, plain);
        ASSERT_EQ(a.found, d.found) << a.reason << " / " << d.reason;
        if (!a.found) continue;
        EXPECT_NEAR(a.total, d.total, 1e-9 * d.total);
        EXPECT_LE(a.expanded, d.expanded);
        expectSafePath(p.field, a.path, p.start, p.goal);
        // The reported cost is the sum of the moves' costs.
        CostParts sum;
        for (size_t i = 1; i < a.path.size(); ++i)
          sum += moveCost(p.field, a.path[i - 1], a.path[i], 40.0);
        EXPECT_NEAR(sum.weighted(k), a.total, 1e-9 * a.total);
      }
    }
  }
}

TEST(CompareGrid, PaperScenarioPathsKeepOutOfKillZones) {
  const Planner planner(paper().threats, paper().planner);
  for (const sim::TargetSpec& t : paper().targets) {
    const GridResult r = planGrid(paper().threats, paper().uav.start, t.position, 0.5,
                                  GridOptions{50.0, planner.costPieceLength(), true});
    ASSERT_TRUE(r.found) << t.id << ": " << r.reason;
    expectSafePath(paper().threats, r.path, paper().uav.start, t.position);
    EXPECT_EQ(r.cells, 80u * 80u);
    EXPECT_LT(r.expanded, r.cells);
  }
}

TEST(CompareGrid, EmptyFieldFindsNearlyTheStraightLine) {
  ThreatField empty;
  empty.battlefield = planner::Rect{{0.0, 0.0}, {1000.0, 1000.0}};
  const GridOptions fine{5.0, 100.0, true};
  // Along the diagonal an 8-connected grid can fly the straight line (up to the joins).
  const Vec2 a{12.0, 13.0}, b{988.0, 987.0};
  const GridResult diag = planGrid(empty, a, b, 0.5, fine);
  ASSERT_TRUE(diag.found);
  EXPECT_LT(planner::polylineLength(diag.path), 1.01 * (b - a).norm());
  // At 22.5 degrees, the worst direction, octile moves are 1/cos(22.5) - ... = 8.24% longer.
  const Vec2 c{10.0, 300.0},
      d = c + 900.0 * Vec2(std::cos(std::numbers::pi / 8), std::sin(std::numbers::pi / 8));
  const GridResult skew = planGrid(empty, c, d, 0.5, fine);
  ASSERT_TRUE(skew.found);
  const double octile =
      (std::sqrt(2.0) - 1.0) * std::sin(std::numbers::pi / 8) + std::cos(std::numbers::pi / 8);
  EXPECT_LT(planner::polylineLength(skew.path), (octile + 0.01) * (d - c).norm());
  // k = 1 on an empty field: every path is free; the grid still returns one.
  EXPECT_TRUE(planGrid(empty, a, b, 1.0, fine).found);
}

// Where the planner costs a flown polyline by one rule (an APF leg: polylineCost in pieces of
// costPieceLength()), the common yardstick is that rule: a plan that is one direct leg (a single
// radar gives no roadmap) is judged at exactly its own plan.total, and so is every connector.
TEST(CompareEvaluator, CommonYardstickIsThePlannersRuleForFlownLegs) {
  ThreatField one;
  one.battlefield = planner::Rect{{0.0, 0.0}, {1000.0, 1000.0}};
  one.radars.push_back({"R", {500.0, 480.0}, 60.0, 1.0e9});
  // A SAM site at the radar: still one distinct Voronoi generator, so still no roadmap.
  one.sams.push_back({"S", {500.0, 480.0}, 5.0, 100.0, 100.0});
  const Planner direct(one, planner::PlannerParams{});
  const Vec2 a{50.0, 60.0}, b{950.0, 900.0};
  const planner::Plan plan = direct.plan({a, b});
  ASSERT_TRUE(plan.found()) << plan.reason;
  ASSERT_EQ(plan.parts.size(), 1u);
  EXPECT_EQ(plan.parts[0].kind, planner::PlanPart::Kind::Direct);
  const PathMetrics m = evaluatePath(one, plan.path, a, b, direct.costPieceLength(), plan.k);
  EXPECT_TRUE(m.found);
  EXPECT_NEAR(m.J, plan.total, 1e-9 * plan.total);

  const Planner paperPlanner(paper().threats, paper().planner);
  for (const sim::TargetSpec& t : paper().targets) {
    const planner::Plan p = paperPlanner.plan({paper().uav.start, t.position});
    ASSERT_TRUE(p.found()) << t.id;
    for (const planner::PlanPart& part : p.parts) {
      if (part.kind == planner::PlanPart::Kind::Route) continue;
      const double e =
          planner::polylineCost(paper().threats, part.points, paperPlanner.costPieceLength())
              .weighted(p.k);
      EXPECT_NEAR(e, part.cost.weighted(p.k), 1e-9 * e) << t.id;
    }
  }
}

// A route is not one polyline to the planner: it costs each Voronoi edge as one segment (three
// samples, one whole SAM term each) and only the end pieces pro rata, so the common yardstick,
// which cuts the whole path into equal pieces, judges a roadmap plan differently from its own
// plan.total (docs/comparison.md). Measured on the paper scenario at k = 0.5: -0.2%, +0.6% and
// -10.0% for targets 1-3; the test bounds the difference and records it.
TEST(CompareEvaluator, CommonYardstickOnPaperRoutesDiffersFromPlanTotal) {
  const Planner planner(paper().threats, paper().planner);
  for (size_t i = 0; i < paper().targets.size(); ++i) {
    const Vec2 goal = paper().targets[i].position;
    const planner::Plan plan = planner.plan({paper().uav.start, goal});
    ASSERT_TRUE(plan.found());
    const PathMetrics m = evaluatePath(paper().threats, plan.path, paper().uav.start, goal,
                                       planner.costPieceLength(), plan.k);
    EXPECT_TRUE(m.found);
    EXPECT_NEAR(m.length, plan.length(), 1e-9 * plan.length());
    EXPECT_NEAR(m.margin, plan.minRadarMargin, 1e-9);
    const double percent = 100.0 * (m.J / plan.total - 1.0);
    EXPECT_LT(std::fabs(percent), 15.0) << paper().targets[i].id;
    ::testing::Test::RecordProperty("yardstick_vs_plan_total_percent_" + paper().targets[i].id,
                                    std::to_string(percent));
  }
}

TEST(CompareOmpl, SamplingPathsKeepOutOfKillZones) {
  initOmpl(7);
  const Planner planner(paper().threats, paper().planner);
  const Vec2 start = paper().uav.start, goal = paper().targets[0].position;
  for (OmplAlgorithm a : {OmplAlgorithm::RRTstar, OmplAlgorithm::PRMstar, OmplAlgorithm::BITstar}) {
    SCOPED_TRACE(toString(a));
    const OmplResult r =
        planOmpl(paper().threats, start, goal, 0.5, OmplOptions{a, 0.1, planner.costPieceLength()});
    ASSERT_TRUE(r.found) << r.status;
    expectSafePath(paper().threats, r.path, start, goal);
    EXPECT_GT(r.vertices, 2u);
  }
  const Problem p = randomProblem(3, 10, 3, 1000.0);
  const OmplResult r =
      planOmpl(p.field, p.start, p.goal, 0.5, OmplOptions{OmplAlgorithm::RRTstar, 0.1, 40.0});
  ASSERT_TRUE(r.found) << r.status;
  expectSafePath(p.field, r.path, p.start, p.goal);
  CostParts sum;
  for (size_t i = 1; i < r.path.size(); ++i)
    sum += moveCost(p.field, r.path[i - 1], r.path[i], 40.0);
  EXPECT_NEAR(sum.weighted(0.5), r.total, 1e-9 * r.total);
}

}  // namespace
}  // namespace uav::compare

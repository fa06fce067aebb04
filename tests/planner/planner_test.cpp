#include "planner/planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "planner/field_generators.h"
#include "random_field.h"
#include "scenario/scenario.h"

namespace uav::planner {
namespace {

const char* kPaperScenario = "scenarios/paper-fig4.json";  // tests run from the source root

void expectSafePlan(const Planner& planner, const Plan& plan, const Vec2& start, const Vec2& goal) {
  ASSERT_EQ(plan.status, PlanStatus::Found) << plan.reason;
  ASSERT_GE(plan.path.size(), 2u);
  EXPECT_EQ(plan.path.front(), start);
  EXPECT_EQ(plan.path.back(), goal);
  // More than r0 from every radar, checked segment by segment here, not trusted from the plan.
  for (size_t i = 1; i < plan.path.size(); ++i) {
    for (const Radar& r : planner.field().radars) {
      EXPECT_GT(distancePointSegment(plan.path[i - 1], plan.path[i], r.position), r.killRadius);
    }
  }
  // The cost is the sum of its parts, and J is equation (4) on the total.
  CostParts sum;
  for (const PlanPart& p : plan.parts) sum += p.cost;
  EXPECT_DOUBLE_EQ(plan.cost.fuel, sum.fuel);
  EXPECT_NEAR(plan.cost.fuel, polylineLength(plan.path), 1e-6 * plan.cost.fuel);
  EXPECT_DOUBLE_EQ(plan.total, plan.k * (sum.radar + sum.sam) + (1 - plan.k) * sum.fuel);
}

TEST(Planner, PaperScenarioPlanReachesTargetOneSafely) {
  const sim::Scenario sc = sim::loadScenario(kPaperScenario);
  const Planner planner(sc.threats, sc.planner);
  const Vec2 goal = sc.targets.at(0).position;
  EXPECT_FALSE(planner.insideThreatRegion(sc.uav.start)) << "the paper's start lies outside";
  const Plan plan = planner.plan({sc.uav.start, goal, sc.uav.headingRad});
  expectSafePlan(planner, plan, sc.uav.start, goal);
  ASSERT_EQ(plan.parts.size(), 3u);
  EXPECT_EQ(plan.parts[0].kind, PlanPart::Kind::StartConnector);
  const PlanPart& route = plan.parts[1];
  EXPECT_EQ(route.kind, PlanPart::Kind::Route);
  EXPECT_GT(route.cost.fuel, 100.0) << "the route follows Voronoi edges for a good part";
  // Every piece of the route lies on a Voronoi edge: its midpoint is equidistant from that
  // edge's two generators.
  const VoronoiRoadmap& map = planner.roadmap();
  for (size_t i = 1; i < route.points.size(); ++i) {
    const Vec2 mid = 0.5 * (route.points[i - 1] + route.points[i]);
    bool onEdge = false;
    for (const RoadmapEdge& e : map.edges)
      onEdge = onEdge || distancePointSegment(map.edgeStart(e), map.edgeEnd(e), mid) < 1e-6;
    EXPECT_TRUE(onEdge) << "route piece " << i << " is off the roadmap";
  }
}

TEST(Planner, EveryPlanKeepsClearOfKillZonesOnRandomFields) {
  int found = 0;
  for (uint64_t seed = 1; seed <= 30; ++seed) {
    const ThreatField f = testing::randomField(seed, 12, 3);
    const Planner planner(f, PlannerParams{});
    const Vec2 start{5, 5}, goal{995, 990};
    const Plan plan = planner.plan({start, goal});
    if (plan.status == PlanStatus::Found) {
      ++found;
      expectSafePlan(planner, plan, start, goal);
      EXPECT_GT(plan.minRadarMargin, 0.0);
    } else {
      EXPECT_FALSE(plan.reason.empty());
    }
  }
  EXPECT_GE(found, 25);  // sparse fields: nearly all have a safe plan
}

// As k rises the plan may trade length for safety, never the other way round.
void expectMonotoneInK(const ThreatField& f, PlannerParams params, const Vec2& start,
                       const Vec2& goal, double heading) {
  double lastThreat = INFINITY, lastLength = -INFINITY;
  // Equal-cost plans can differ only by rounding in the summation order: 1e-9 relative.
  for (int i = 0; i <= 10; ++i) {
    params.k = i / 10.0;
    const Planner planner(f, params);
    const Plan plan = planner.plan({start, goal, heading});
    ASSERT_EQ(plan.status, PlanStatus::Found) << "k=" << params.k << ": " << plan.reason;
    const double threat = plan.cost.radar + plan.cost.sam;
    EXPECT_LE(threat, lastThreat * (1 + 1e-9)) << "k=" << params.k;
    EXPECT_GE(plan.length(), lastLength * (1 - 1e-9)) << "k=" << params.k;
    lastThreat = threat;
    lastLength = plan.length();
  }
}

TEST(Planner, ThreatNeverRisesAndLengthNeverFallsWithKOnPaperScenario) {
  const sim::Scenario sc = sim::loadScenario(kPaperScenario);
  for (const sim::TargetSpec& t : sc.targets) {
    expectMonotoneInK(sc.threats, sc.planner, sc.uav.start, t.position, sc.uav.headingRad);
  }
}

TEST(Planner, ThreatNeverRisesAndLengthNeverFallsWithKOnRandomFields) {
  for (uint64_t seed = 100; seed < 110; ++seed) {
    const ThreatField f = testing::randomField(seed, 10, 3);
    const Planner probe(f, PlannerParams{});
    if (!probe.plan({{5, 500}, {995, 500}}).found()) continue;
    expectMonotoneInK(f, PlannerParams{}, {5, 500}, {995, 500}, NAN);
  }
}

TEST(Planner, KVisiblyTradesLengthForThreatOnPaperScenario) {
  const sim::Scenario sc = sim::loadScenario(kPaperScenario);
  PlannerParams p = sc.planner;
  p.k = 0.0;
  const Plan cheap = Planner(sc.threats, p).plan({sc.uav.start, sc.targets[0].position});
  p.k = 1.0;
  const Plan safe = Planner(sc.threats, p).plan({sc.uav.start, sc.targets[0].position});
  ASSERT_TRUE(cheap.found() && safe.found());
  EXPECT_GT(safe.length(), cheap.length() * 1.02) << "the fearful plan should fly farther";
  EXPECT_LT(safe.cost.threat(), cheap.cost.threat() * 0.9) << "and meet less threat";
}

TEST(Planner, SetWeightEqualsAFreshPlanner) {
  const ThreatField f = testing::randomField(5, 15, 4);
  PlannerParams p;
  Planner reused(f, p);
  reused.setWeight(0.9);
  p.k = 0.9;
  const Planner fresh(f, p);
  const Plan a = reused.plan({{5, 5}, {990, 990}}), b = fresh.plan({{5, 5}, {990, 990}});
  ASSERT_EQ(a.status, b.status);
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.total, b.total);
}

TEST(Planner, TheSamePlanWithItsConnectorsWalkedOnOneThreadOrOnTwo) {
  // The connectors' APF walks run at once on every core, each into its own slot: one thread
  // and two give the same plan to the bit, on uniform and clustered fields, with a heading.
  for (FieldLayout layout : {FieldLayout::Uniform, FieldLayout::Clustered}) {
    const ThreatField f = scaleField(3, 1000, layout);
    PlannerParams one, two;
    one.connectorThreads = 1;
    two.connectorThreads = 2;
    const Planner a(f, one), b(f, two);
    for (const PlanRequest& r :
         {PlanRequest{{200, 200}, {3800, 3800}, NAN}, PlanRequest{{900, 300}, {3500, 3650}, 0.7}}) {
      const Plan pa = a.plan(r), pb = b.plan(r);
      ASSERT_EQ(pa.status, PlanStatus::Found) << pa.reason;
      ASSERT_EQ(pb.status, pa.status);
      EXPECT_EQ(pa.path, pb.path);
      EXPECT_EQ(pa.routeEdges, pb.routeEdges);
      EXPECT_EQ(pa.total, pb.total);
      EXPECT_EQ(pa.minRadarMargin, pb.minRadarMargin);
    }
  }
}

TEST(Planner, StartOrGoalInKillZoneIsAStatus) {
  ThreatField f = testing::randomField(3, 8, 0);
  const Planner planner(f, PlannerParams{});
  const Vec2 radar = f.radars[0].position;
  EXPECT_EQ(planner.plan({radar, {990, 990}}).status, PlanStatus::StartInKillZone);
  EXPECT_EQ(planner.plan({{990, 990}, radar}).status, PlanStatus::GoalInKillZone);
}

TEST(Planner, GoalWalledInByKillZonesHasNoSafePath) {
  // A ring of overlapping kill zones around the goal, plus a few outer threats for a roadmap.
  ThreatField f;
  f.battlefield = Rect{{0, 0}, {1000, 1000}};
  for (int i = 0; i < 12; ++i) {
    const double a = i * std::numbers::pi / 6;
    f.radars.push_back(
        {"W" + std::to_string(i), {500 + 150 * std::cos(a), 500 + 150 * std::sin(a)}, 50, 1e9});
  }
  f.radars.push_back({"O1", {150, 150}, 30, 1e9});
  f.radars.push_back({"O2", {850, 150}, 30, 1e9});
  const Planner planner(f, PlannerParams{});
  const Plan plan = planner.plan({{50, 950}, {500, 500}});
  EXPECT_EQ(plan.status, PlanStatus::NoSafePath);
  EXPECT_FALSE(plan.reason.empty());
}

TEST(Planner, NoRoadmapFallsBackToOneApfLeg) {
  ThreatField f;
  f.battlefield = Rect{{0, 0}, {1000, 1000}};
  f.radars.push_back({"A", {500, 500}, 50, 1e9});
  const Planner planner(f, PlannerParams{});
  ASSERT_TRUE(planner.roadmap().edges.empty());
  const Plan plan = planner.plan({{100, 480}, {900, 520}});
  expectSafePlan(planner, plan, {100, 480}, {900, 520});
  ASSERT_EQ(plan.parts.size(), 1u);
  EXPECT_EQ(plan.parts[0].kind, PlanPart::Kind::Direct);
}

}  // namespace
}  // namespace uav::planner

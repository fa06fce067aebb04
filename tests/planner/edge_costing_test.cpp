// Edge costs when reached (EdgeCosting::WhenReached) against costs at the build: the same plans,
// costs, graphs and threat changes to the bit, with a part of the roadmap costed where a plan
// needs a part; and the search with its weights asked as it goes against the weighted graph's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <thread>

#include "graph_arcs.h"
#include "planner/field_generators.h"
#include "planner/planner.h"
#include "random_field.h"

namespace uav::planner {
namespace {

PlannerParams withCosting(EdgeCosting costing, double k = 0.5) {
  PlannerParams p;
  p.k = k;
  p.edgeCosting = costing;
  return p;
}

/// The roadmap's vertex nearest p outside every kill zone.
Vec2 vertexNear(const Planner& p, const Vec2& at) {
  Vec2 best = at;
  double bestSq = std::numeric_limits<double>::infinity();
  for (const Vec2& v : p.roadmap().nodes) {
    if ((v - at).squaredNorm() < bestSq && !p.field().inKillZone(v)) {
      best = v;
      bestSq = (v - at).squaredNorm();
    }
  }
  return best;
}

void expectSameCost(const CostParts& a, const CostParts& b) {
  EXPECT_EQ(a.fuel, b.fuel);
  EXPECT_EQ(a.radar, b.radar);
  EXPECT_EQ(a.sam, b.sam);
  EXPECT_EQ(a.lethal, b.lethal);
}

/// The same plan to the bit: status, every part's points and cost, the route's nodes and edges.
void expectSamePlan(const Plan& a, const Plan& b) {
  ASSERT_EQ(a.status, b.status);
  EXPECT_EQ(a.fallback, b.fallback);
  ASSERT_EQ(a.parts.size(), b.parts.size());
  for (size_t i = 0; i < a.parts.size(); ++i) {
    EXPECT_EQ(a.parts[i].kind, b.parts[i].kind);
    EXPECT_EQ(a.parts[i].points, b.parts[i].points) << "part " << i;
    expectSameCost(a.parts[i].cost, b.parts[i].cost);
  }
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.total, b.total);
  EXPECT_EQ(a.routeNodes, b.routeNodes);
  EXPECT_EQ(a.routeEdges, b.routeEdges);
}

void expectSameCosts(const Planner& a, const Planner& b) {
  ASSERT_EQ(a.edgeCosts().size(), b.edgeCosts().size());
  for (size_t i = 0; i < a.edgeCosts().size(); ++i)
    expectSameCost(a.edgeCosts()[i], b.edgeCosts()[i]);
  EXPECT_TRUE(testing::arcLists(a.graph()) == testing::arcLists(b.graph()));
  EXPECT_EQ(a.safeEdgeCount(), b.safeEdgeCount());
  EXPECT_EQ(a.costPieceLength(), b.costPieceLength());
}

class EdgeCostingAtScale : public ::testing::TestWithParam<FieldLayout> {};

TEST_P(EdgeCostingAtScale, PlansWhenReachedEqualPlansAtBuildBitForBit) {
  const ThreatField field = scaleField(21, 3000, GetParam());
  const Planner atBuild(field, withCosting(EdgeCosting::AtBuild));
  const Planner whenReached(field, withCosting(EdgeCosting::WhenReached));
  ASSERT_FALSE(whenReached.threatSums().exact()) << "the test field must be summed at scale";
  const size_t edges = whenReached.roadmap().edges.size();
  EXPECT_EQ(whenReached.costedEdgeCount(), 0u);
  EXPECT_EQ(atBuild.costedEdgeCount(), edges);
  EXPECT_EQ(whenReached.safeEdgeCount(), atBuild.safeEdgeCount());
  EXPECT_EQ(whenReached.costPieceLength(), atBuild.costPieceLength());
  for (uint32_t i = 0; i < edges; ++i)
    ASSERT_EQ(whenReached.edgeLethal(i), atBuild.edgeLethal(i)) << "edge " << i;

  // A leg in one part of the field first: it must cost a part of the roadmap, not all of it.
  const Vec2 a = vertexNear(atBuild, {1800.0, 1800.0}), b = vertexNear(atBuild, {2200.0, 2200.0});
  expectSamePlan(whenReached.plan({a, b}), atBuild.plan({a, b}));
  ASSERT_EQ(atBuild.plan({a, b}).status, PlanStatus::Found) << atBuild.plan({a, b}).reason;
  const size_t afterLocal = whenReached.costedEdgeCount();
  EXPECT_GT(afterLocal, 0u);
  EXPECT_LT(afterLocal, edges / 4) << "a local leg costed most of the roadmap";
  // Again: the costs kept from the first plan give the same plan.
  expectSamePlan(whenReached.plan({b, a}), atBuild.plan({b, a}));
  // Across the field: the search goes far, and the rest is costed at once on the way.
  const Vec2 c = vertexNear(atBuild, {200.0, 200.0}), d = vertexNear(atBuild, {3800.0, 3800.0});
  expectSamePlan(whenReached.plan({c, d}), atBuild.plan({c, d}));
  EXPECT_GT(whenReached.costedEdgeCount(), afterLocal);
  expectSameCosts(whenReached, atBuild);
  EXPECT_EQ(whenReached.costedEdgeCount(), edges);
}

TEST_P(EdgeCostingAtScale, AnotherWeightWhenReachedEqualsAtBuild) {
  const ThreatField field = scaleField(22, 2000, GetParam());
  Planner atBuild(field, withCosting(EdgeCosting::AtBuild));
  Planner whenReached(field, withCosting(EdgeCosting::WhenReached));
  const Vec2 a = vertexNear(atBuild, {1800.0, 2300.0}), b = vertexNear(atBuild, {2000.0, 2150.0});
  for (double k : {0.1, 0.9}) {
    atBuild.setWeight(k);
    whenReached.setWeight(k);
    expectSamePlan(whenReached.plan({a, b}), atBuild.plan({a, b}));
  }
  expectSameCosts(whenReached, atBuild);  // the weighted graph, built now, at k = 0.9
}

TEST_P(EdgeCostingAtScale, ThreatChangesAfterPlansWhenReachedEqualAtBuild) {
  const ThreatField field = scaleField(23, 3000, GetParam());
  Planner atBuild(field, withCosting(EdgeCosting::AtBuild));
  Planner whenReached(field, withCosting(EdgeCosting::WhenReached));
  const Vec2 a = vertexNear(atBuild, {1800.0, 1800.0}), b = vertexNear(atBuild, {2200.0, 2200.0});
  expectSamePlan(whenReached.plan({a, b}), atBuild.plan({a, b}));
  ThreatChange popUp;
  popUp.kind = ThreatChange::Kind::AddRadar;
  popUp.radar.id = "P1";
  popUp.radar.position = (a + b) / 2.0 + Vec2(30.0, -20.0);
  popUp.radar.killRadius = 25.0;
  popUp.radar.gain = 1.0e10 * std::pow(25.0 / 120.0, 4);
  const ThreatUpdate u1 = atBuild.apply({popUp});
  const ThreatUpdate u2 = whenReached.apply({popUp});
  EXPECT_EQ(u1.updates, u2.updates);
  EXPECT_EQ(u1.rebuilds, u2.rebuilds);
  expectSameCosts(whenReached, atBuild);
  expectSamePlan(whenReached.plan({a, b}), atBuild.plan({a, b}));
}

TEST_P(EdgeCostingAtScale, ConcurrentPlansOnOnePlannerEqualPlansAtBuild) {
  // Plans from several threads share one planner's costs when reached (the Python module and
  // the campaigns plan so); each must be the plan a planner costed at the build makes.
  const ThreatField field = scaleField(24, 2000, GetParam());
  const Planner atBuild(field, withCosting(EdgeCosting::AtBuild));
  const Planner whenReached(field, withCosting(EdgeCosting::WhenReached));
  std::vector<std::pair<Vec2, Vec2>> legs;
  for (int i = 0; i < 4; ++i) {
    const Vec2 from(1000.0 + 500.0 * i, 1200.0 + 300.0 * i);
    legs.emplace_back(vertexNear(atBuild, from), vertexNear(atBuild, from + Vec2(400.0, 250.0)));
  }
  std::vector<Plan> plans(legs.size());
  std::vector<std::thread> threads;
  for (size_t i = 0; i < legs.size(); ++i)
    threads.emplace_back([&, i] { plans[i] = whenReached.plan({legs[i].first, legs[i].second}); });
  for (std::thread& t : threads) t.join();
  for (size_t i = 0; i < legs.size(); ++i)
    expectSamePlan(plans[i], atBuild.plan({legs[i].first, legs[i].second}));
}

INSTANTIATE_TEST_SUITE_P(Layouts, EdgeCostingAtScale,
                         ::testing::Values(FieldLayout::Uniform, FieldLayout::Clustered),
                         [](const auto& info) {
                           return info.param == FieldLayout::Uniform ? "Uniform" : "Clustered";
                         });

TEST(EdgeCosting, SmallFieldsAndZeroKillRadiiAreCostedAtTheBuild) {
  const Planner small(testing::randomField(5, 40, 10), withCosting(EdgeCosting::WhenReached));
  ASSERT_TRUE(small.threatSums().exact());
  EXPECT_EQ(small.costedEdgeCount(), small.roadmap().edges.size());
  ThreatField field = scaleField(25, 2000, FieldLayout::Uniform);
  field.radars[7].killRadius = 0.0;  // a sample point on it would be lethal unseen by the tests
  const Planner zero(field, withCosting(EdgeCosting::WhenReached));
  ASSERT_FALSE(zero.threatSums().exact());
  EXPECT_EQ(zero.costedEdgeCount(), zero.roadmap().edges.size());
}

TEST(DijkstraWith, WeightsAskedAsItGoesEqualTheWeightedGraphsSearch) {
  // Random graphs with loops, parallel edges, zero, infinite and negative weights (left out).
  std::mt19937_64 rng(3);
  for (int round = 0; round < 50; ++round) {
    const uint32_t n = 2 + static_cast<uint32_t>(rng() % 60);
    const size_t m = rng() % (4 * n);
    std::vector<std::pair<uint32_t, uint32_t>> ends;
    std::vector<double> weights;
    for (size_t i = 0; i < m; ++i) {
      ends.emplace_back(static_cast<uint32_t>(rng() % n), static_cast<uint32_t>(rng() % n));
      const int kind = static_cast<int>(rng() % 10);
      weights.push_back(kind == 0   ? std::numeric_limits<double>::infinity()
                        : kind == 1 ? -1.0
                        : kind == 2 ? 0.0
                                    : static_cast<double>(rng() % 5));  // ties on purpose
    }
    const Graph weighted(n, ends, weights);
    const Graph topology(n, ends, std::vector<double>(m, 0.0));
    std::vector<size_t> asked(m, 0);
    const std::vector<Source> sources = {{static_cast<uint32_t>(rng() % n), 0.0},
                                         {static_cast<uint32_t>(rng() % n), 1.5}};
    const std::vector<uint32_t> targets = {static_cast<uint32_t>(rng() % n),
                                           static_cast<uint32_t>(rng() % n), n + 3};
    const auto expected = dijkstra(weighted, sources, targets);
    const auto got = dijkstraWith(
        topology,
        [&](const Graph::Arc& a) {
          ++asked[a.edge];
          return weights[a.edge];
        },
        sources, targets);
    ASSERT_EQ(got.size(), expected.size());
    for (size_t t = 0; t < got.size(); ++t) {
      EXPECT_EQ(got[t].status, expected[t].status) << "round " << round;
      EXPECT_EQ(got[t].cost, expected[t].cost);
      EXPECT_EQ(got[t].nodes, expected[t].nodes);
      EXPECT_EQ(got[t].edges, expected[t].edges);
    }
    // An edge is asked at most once per end it is relaxed from (twice), never more.
    for (size_t e = 0; e < m; ++e) EXPECT_LE(asked[e], 2u) << "edge " << e;
  }
}

}  // namespace
}  // namespace uav::planner

#include "planner/corridor/corridor_graph.h"

#include <gtest/gtest.h>

#include <random>

#include "free_space_grid.h"
#include "planner/field_generators.h"
#include "planner/planner.h"
#include "random_field.h"

namespace uav::planner {
namespace {

void expectSafe(const ThreatField& f, const Polyline& path, const Vec2& s, const Vec2& g) {
  ASSERT_GE(path.size(), 2u);
  EXPECT_EQ(path.front(), s);
  EXPECT_EQ(path.back(), g);
  EXPECT_GT(clearMargin(f, path), 0.0);
  for (const Vec2& p : path) EXPECT_TRUE(f.battlefield.contains(p));
}

// The graph is complete: wherever a 4 km grid finds a safe way, the graph does too; where the
// graph finds none, neither does the grid; and every route it returns is safe.
TEST(CorridorGraph, FindsAWayWheneverAFineGridDoesAndOnlySafeOnes) {
  int connected = 0, cut = 0;
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    // From sparse (10 radars) to so dense (130) that kill zones cover most of the field.
    const int radars = 10 + static_cast<int>(seed % 5) * 30;
    const ThreatField f = testing::randomField(seed, radars, 4, 1000.0, 30.0, 90.0);
    const Planner planner(f, PlannerParams{});
    const CorridorGraph& g = planner.corridors();
    std::mt19937_64 rng(seed);
    const Vec2 s = testing::randomFreePoint(f, rng), t = testing::randomFreePoint(f, rng);
    const bool grid = testing::gridConnects(f, s, t, 4.0);
    const std::vector<CorridorRoute> routes = g.routes(s, t, 0.5, 3);
    if (grid) {
      EXPECT_FALSE(routes.empty()) << "seed " << seed << ": the grid finds a way, not the graph";
    }
    if (routes.empty()) {
      ++cut;
      EXPECT_FALSE(grid);
      const CorridorBlock b = g.blocked(s, t);
      EXPECT_NE(b.reason.find("enclosed by the kill zones of"), std::string::npos) << b.reason;
      EXPECT_FALSE(b.enclosingThreats.empty());
    } else {
      ++connected;
    }
    for (const CorridorRoute& r : routes) expectSafe(f, r.path, s, t);
  }
  EXPECT_GE(connected, 10);
  EXPECT_GE(cut, 3) << "the dense fields enclose some points";
}

TEST(CorridorGraph, AlternativesGoRoundTheDiscsDifferentlyAndCostMore) {
  const ThreatField f = testing::randomField(2, 20, 4);
  const Planner planner(f, PlannerParams{});
  const Vec2 s{5, 5}, g{995, 990};
  const std::vector<CorridorRoute> routes = planner.corridors().routes(s, g, 0.5, 4, 1.0);
  ASSERT_GE(routes.size(), 3u);
  std::vector<Vec2> radars;
  for (const Radar& r : f.radars) radars.push_back(r.position);
  const HomotopyChecker classes(radars);
  for (size_t i = 0; i < routes.size(); ++i) {
    if (i > 0) {
      EXPECT_GE(routes[i].total, routes[0].total);
    }
    EXPECT_NEAR(routes[i].total, routes[i].cost.weighted(0.5), 1e-9 * routes[i].total);
    for (size_t j = 0; j < i; ++j) {
      EXPECT_FALSE(classes.sameClass(routes[i].path, routes[j].path));
    }
  }
}

TEST(CorridorGraph, AStartOrGoalOnAKillCircleIsLeftAlongTheRadius) {
  ThreatField f;
  f.battlefield = Rect{{0, 0}, {1000, 1000}};
  f.radars = {{"R1", {500, 500}, 100, 1e9}};
  const Planner planner(f, PlannerParams{});
  const Vec2 s{400, 500};  // exactly on the circle
  const Vec2 g{800, 900};
  const auto routes = planner.corridors().routes(s, g, 0.5, 1);
  ASSERT_EQ(routes.size(), 1u);
  expectSafe(f, routes[0].path, s, g);
  EXPECT_LT(routes[0].path[1].x(), 400.0) << "the first step leaves the circle outwards";
  const auto back = planner.corridors().routes(g, s, 0.5, 1);
  ASSERT_EQ(back.size(), 1u);
  expectSafe(f, back[0].path, g, s);
}

TEST(CorridorGraph, APassageAlongTheBorderIsACorridor) {
  // Three radars in a column whose kill zones overlap, leaving only a strip along the top and
  // the bottom border free (the ordinary Voronoi roadmap has no edge there).
  ThreatField f;
  f.battlefield = Rect{{0, 0}, {1000, 1000}};
  f.radars = {
      {"R1", {500, 250}, 180, 1e9}, {"R2", {500, 500}, 180, 1e9}, {"R3", {500, 750}, 180, 1e9}};
  const Planner planner(f, PlannerParams{});
  const auto routes = planner.corridors().routes({100, 500}, {900, 500}, 0.5, 2);
  ASSERT_EQ(routes.size(), 2u) << "one way along the top border and one along the bottom";
  for (const CorridorRoute& r : routes) expectSafe(f, r.path, {100, 500}, {900, 500});
}

}  // namespace
}  // namespace uav::planner

namespace uav::planner {
namespace {

// The graph is built on every core, each cell's arcs on their own: one thread and two give the
// same nodes, arcs and costs, so the same routes to the last bit.
TEST(CorridorGraph, TheSameGraphOnOneThreadAndOnTwo) {
  const ThreatField field = scaleField(21, 300);
  RefinedParams one, two;
  one.threads = 1;
  two.threads = 2;
  const CorridorGraph a(field, 80.0, one), b(field, 80.0, two);
  ASSERT_EQ(a.nodes(), b.nodes());
  ASSERT_EQ(a.arcCount(), b.arcCount());
  for (size_t i = 0; i < a.arcCount(); i += 97) EXPECT_EQ(a.arcPath(i), b.arcPath(i)) << i;
  for (double k : {0.0, 0.5, 1.0}) {
    const auto ra = a.routes({200.0, 200.0}, {3800.0, 3700.0}, k, 3);
    const auto rb = b.routes({200.0, 200.0}, {3800.0, 3700.0}, k, 3);
    ASSERT_EQ(ra.size(), rb.size());
    ASSERT_FALSE(ra.empty());
    for (size_t r = 0; r < ra.size(); ++r) {
      EXPECT_EQ(ra[r].path, rb[r].path);
      EXPECT_EQ(ra[r].cost.radar, rb[r].cost.radar);
      EXPECT_EQ(ra[r].cost.sam, rb[r].cost.sam);
      EXPECT_EQ(ra[r].total, rb[r].total);
    }
  }
}

}  // namespace
}  // namespace uav::planner

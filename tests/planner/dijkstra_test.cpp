#include "planner/roadmap/dijkstra.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "graph_arcs.h"

namespace uav::planner {
namespace {

struct SmallGraph {
  uint32_t n;
  std::vector<std::pair<uint32_t, uint32_t>> ends;
  std::vector<double> weights;
};

SmallGraph randomGraph(uint64_t seed) {
  std::mt19937_64 rng(seed);
  SmallGraph g;
  g.n = 3 + rng() % 6;
  for (uint32_t a = 0; a < g.n; ++a) {
    for (uint32_t b = a + 1; b < g.n; ++b) {
      if (rng() % 100 < 45) {
        g.ends.push_back({a, b});
        const uint64_t r = rng() % 100;
        // Some infinite edges (kill zones) and some equal weights (ties).
        g.weights.push_back(r < 10 ? std::numeric_limits<double>::infinity() : double(1 + r % 9));
      }
    }
  }
  return g;
}

// Cheapest simple path by exhaustive enumeration.
double bruteForce(const SmallGraph& g, uint32_t s, uint32_t t) {
  double best = std::numeric_limits<double>::infinity();
  std::vector<char> used(g.n, 0);
  std::function<void(uint32_t, double)> go = [&](uint32_t v, double cost) {
    if (v == t) {
      best = std::min(best, cost);
      return;
    }
    used[v] = 1;
    for (size_t i = 0; i < g.ends.size(); ++i) {
      if (!std::isfinite(g.weights[i])) continue;
      auto [a, b] = g.ends[i];
      const uint32_t w = a == v ? b : b == v ? a : UINT32_MAX;
      if (w != UINT32_MAX && !used[w]) go(w, cost + g.weights[i]);
    }
    used[v] = 0;
  };
  go(s, 0.0);
  return best;
}

TEST(Dijkstra, EqualsBruteForceOnRandomGraphs) {
  for (uint64_t seed = 1; seed <= 300; ++seed) {
    const SmallGraph sg = randomGraph(seed);
    const Graph g(sg.n, sg.ends, sg.weights);
    for (uint32_t t = 1; t < sg.n; ++t) {
      const ShortestPath sp = dijkstra(g, {{0, 0.0}}, {t})[0];
      const double expected = bruteForce(sg, 0, t);
      if (std::isinf(expected)) {
        EXPECT_EQ(sp.status, SearchStatus::Unreachable) << "seed " << seed << " t " << t;
        continue;
      }
      ASSERT_EQ(sp.status, SearchStatus::Found) << "seed " << seed << " t " << t;
      EXPECT_DOUBLE_EQ(sp.cost, expected) << "seed " << seed << " t " << t;
      // The reported route is a real path whose weights add up to the cost.
      ASSERT_EQ(sp.edges.size() + 1, sp.nodes.size());
      EXPECT_EQ(sp.nodes.front(), 0u);
      EXPECT_EQ(sp.nodes.back(), t);
      double sum = 0.0;
      for (size_t i = 0; i < sp.edges.size(); ++i) {
        auto [a, b] = sg.ends[sp.edges[i]];
        EXPECT_TRUE((a == sp.nodes[i] && b == sp.nodes[i + 1]) ||
                    (b == sp.nodes[i] && a == sp.nodes[i + 1]));
        sum += sg.weights[sp.edges[i]];
      }
      EXPECT_DOUBLE_EQ(sum, sp.cost);
    }
  }
}

TEST(Dijkstra, InfiniteEdgeIsNeverTaken) {
  // 0 -inf- 1 is the only link to 1.
  const Graph g(3, {{0, 1}, {0, 2}}, {std::numeric_limits<double>::infinity(), 1.0});
  EXPECT_EQ(dijkstra(g, {{0, 0.0}}, {1})[0].status, SearchStatus::Unreachable);
  EXPECT_EQ(dijkstra(g, {{0, 0.0}}, {2})[0].status, SearchStatus::Found);
}

TEST(Dijkstra, MultiSourceStartsFromTheCheapestLabel) {
  // Sources 0 (label 10) and 1 (label 1); both reach 2 with weight 1.
  const Graph g(3, {{0, 2}, {1, 2}}, {1.0, 1.0});
  const ShortestPath sp = dijkstra(g, {{0, 10.0}, {1, 1.0}}, {2})[0];
  EXPECT_EQ(sp.nodes.front(), 1u);
  EXPECT_DOUBLE_EQ(sp.cost, 2.0);
}

TEST(Dijkstra, TiesAreBrokenTheSameWayEveryTime) {
  // A square 0-1-3 and 0-2-3 of equal weight: the route through the smaller id wins.
  const Graph g(4, {{0, 1}, {0, 2}, {1, 3}, {2, 3}}, {1.0, 1.0, 1.0, 1.0});
  const ShortestPath sp = dijkstra(g, {{0, 0.0}}, {3})[0];
  ASSERT_EQ(sp.nodes.size(), 3u);
  EXPECT_EQ(sp.nodes[1], 1u);
}

using testing::arcLists;

// The edit a roadmap's threat change makes: weights changed (some to infinity and back), ends
// moved, edges gone from the end, moved into a gone one's id, appended, nodes appended, loops.
TEST(GraphPatch, EqualsTheGraphBuiltFromTheChangedList) {
  std::mt19937_64 rng(11);
  size_t grown = 0;  // patches after which some node has more arcs than it had room for
  for (int trial = 0; trial < 200; ++trial) {
    uint32_t n = 2 + rng() % 40;
    std::vector<std::pair<uint32_t, uint32_t>> ends;
    std::vector<double> weights;
    auto weight = [&] {
      const uint64_t r = rng() % 100;
      return r < 15 ? std::numeric_limits<double>::infinity() : double(1 + r % 7);
    };
    for (uint32_t i = 0, m = rng() % (3 * n); i < m; ++i) {
      ends.push_back({uint32_t(rng() % n), uint32_t(rng() % n)});
      weights.push_back(weight());
    }
    Graph patched(n, ends, weights);
    for (int round = 0; round < 6; ++round) {
      std::vector<uint32_t> touched;
      // Edges moved into removed ones' ids and popped, as the Voronoi updater does.
      for (uint64_t k = 0, drops = rng() % 3; k < drops && !ends.empty(); ++k) {
        const auto gone = static_cast<uint32_t>(rng() % ends.size());
        ends[gone] = ends.back();
        weights[gone] = weights.back();
        ends.pop_back();
        weights.pop_back();
        if (gone < ends.size()) touched.push_back(gone);
      }
      n += static_cast<uint32_t>(rng() % 3);
      for (uint64_t k = 0, adds = rng() % 4; k < adds; ++k) {
        touched.push_back(static_cast<uint32_t>(ends.size()));
        ends.push_back({uint32_t(rng() % n), uint32_t(rng() % n)});
        weights.push_back(weight());
      }
      for (uint64_t k = 0, edits = rng() % 6; k < edits && !ends.empty(); ++k) {
        const auto e = static_cast<uint32_t>(rng() % ends.size());
        if (rng() % 3 == 0) ends[e].second = static_cast<uint32_t>(rng() % n);
        weights[e] = weight();
        touched.push_back(e);
      }
      std::sort(touched.begin(), touched.end());
      touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
      std::vector<Graph::EdgeUpdate> updates;
      for (uint32_t e : touched)
        if (e < ends.size()) updates.push_back({e, ends[e].first, ends[e].second, weights[e]});
      const auto before = arcLists(patched);
      patched.patch(n, static_cast<uint32_t>(ends.size()), updates);
      const auto after = arcLists(patched);
      for (size_t v = 0; v < before.size(); ++v) grown += after[v].size() > before[v].size();
      const Graph built(n, ends, weights);
      ASSERT_EQ(arcLists(patched), arcLists(built)) << "trial " << trial << " round " << round;
      ASSERT_EQ(patched.edgeCount(), ends.size());
    }
  }
  EXPECT_GT(grown, 0u) << "no node gained arcs: the test lost its reach";
}

TEST(GraphPatch, RefusesAnUpdatePastTheEdgesOrNodesAndChangesNothing) {
  Graph g(3, {{0, 1}, {1, 2}}, {1.0, 2.0});
  EXPECT_THROW(g.patch(3, 2, {{2, 0, 1, 1.0}}), std::invalid_argument);
  EXPECT_THROW(g.patch(3, 2, {{1, 0, 1, 1.0}, {1, 0, 2, 1.0}}), std::invalid_argument);
  EXPECT_THROW(g.patch(2, 1, {}), std::invalid_argument);
  const auto before = arcLists(g);
  EXPECT_THROW(g.patch(3, 2, {{0, 0, 1, 5.0}, {1, 1, 3, 1.0}}), std::invalid_argument);
  EXPECT_EQ(arcLists(g), before) << "a refused patch changed the graph";
}

}  // namespace
}  // namespace uav::planner

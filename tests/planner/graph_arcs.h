#pragma once
// A search graph as the search sees it, for comparing two graphs built different ways.
#include <cstdint>
#include <tuple>
#include <vector>

#include "planner/roadmap/dijkstra.h"

namespace uav::planner::testing {

/// Every node's arcs (to, edge, weight), in the order the search reads them.
inline std::vector<std::vector<std::tuple<uint32_t, uint32_t, double>>> arcLists(const Graph& g) {
  std::vector<std::vector<std::tuple<uint32_t, uint32_t, double>>> out(g.nodeCount());
  for (uint32_t v = 0; v < g.nodeCount(); ++v)
    for (const Graph::Arc* a = g.begin(v); a != g.end(v); ++a)
      out[v].emplace_back(a->to, a->edge, a->weight);
  return out;
}

}  // namespace uav::planner::testing

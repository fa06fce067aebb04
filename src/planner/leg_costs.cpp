#include "planner/leg_costs.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "planner/planner.h"
#include "planner/roadmap/dijkstra.h"

namespace uav::planner {
namespace {

struct Join {
  uint32_t node;
  double cost;  ///< weighted, of the straight join
};

/// The cost of the straight move [a, b] as a connector is costed, or INFINITY when lethal.
double straightCost(const Planner& planner, const Vec2& a, const Vec2& b) {
  if (planner.threatIndex().lethal(a, b)) return INFINITY;
  const CostParts c = polylineCost(planner.costModel(), planner.threatIndex(), Polyline{a, b},
                                   planner.costPieceLength());
  return c.weighted(planner.params().k);
}

/// The safe straight joins of p to its `count` nearest roadmap nodes (ties: lower id).
std::vector<Join> joinsOf(const Planner& planner, const Vec2& p, size_t count) {
  const std::vector<Vec2>& nodes = planner.roadmap().nodes;
  std::vector<uint32_t> ids(nodes.size());
  std::iota(ids.begin(), ids.end(), 0u);
  auto nearer = [&](uint32_t a, uint32_t b) {
    const double da = (nodes[a] - p).squaredNorm(), db = (nodes[b] - p).squaredNorm();
    return da < db || (da == db && a < b);
  };
  const size_t n = std::min(count, ids.size());
  std::partial_sort(ids.begin(), ids.begin() + static_cast<std::ptrdiff_t>(n), ids.end(), nearer);
  std::vector<Join> out;
  for (size_t i = 0; i < n; ++i) {
    const double c = straightCost(planner, p, nodes[ids[i]]);
    if (std::isfinite(c)) out.push_back({ids[i], c});
  }
  return out;
}

}  // namespace

std::vector<std::vector<LegEstimate>> legEstimates(const Planner& planner,
                                                   const std::vector<Vec2>& points, size_t joins) {
  const size_t n = points.size();
  const std::vector<Vec2>& nodes = planner.roadmap().nodes;
  std::vector<std::vector<LegEstimate>> out(n, std::vector<LegEstimate>(n));
  std::vector<std::vector<Join>> join(n);
  std::vector<uint32_t> targets;
  for (size_t i = 0; i < n; ++i) {
    join[i] = joinsOf(planner, points[i], joins);
    for (const Join& j : join[i]) targets.push_back(j.node);
  }
  std::sort(targets.begin(), targets.end());
  targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
  for (size_t i = 0; i < n; ++i) {
    out[i][i] = {0.0, 0.0};
    for (size_t j = 0; j < n; ++j)
      if (j != i)
        out[i][j] = {straightCost(planner, points[i], points[j]), (points[j] - points[i]).norm()};
    if (join[i].empty() || targets.empty()) continue;
    std::vector<Source> sources;
    for (const Join& s : join[i]) sources.push_back({s.node, s.cost});
    const std::vector<ShortestPath> found = planner.searchRoadmap(sources, targets);
    // Per roadmap node reached: the least J from points[i] and the length of that way.
    std::vector<LegEstimate> reached(nodes.size());
    for (size_t t = 0; t < targets.size(); ++t) {
      const ShortestPath& sp = found[t];
      if (sp.status != SearchStatus::Found) continue;
      double length = (nodes[sp.nodes.front()] - points[i]).norm();
      for (uint32_t e : sp.edges) length += planner.edgeCost(e).fuel;
      reached[targets[t]] = {sp.cost, length};
    }
    for (size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      for (const Join& e : join[j]) {
        const LegEstimate& r = reached[e.node];
        if (r.cost + e.cost < out[i][j].cost)
          out[i][j] = {r.cost + e.cost, r.lengthKm + (points[j] - nodes[e.node]).norm()};
      }
    }
  }
  return out;
}

}  // namespace uav::planner

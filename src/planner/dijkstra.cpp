#include "planner/dijkstra.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <tuple>

namespace uav::planner {

Graph::Graph(uint32_t nodeCount, const std::vector<std::pair<uint32_t, uint32_t>>& ends,
             const std::vector<double>& weights) {
  std::vector<std::vector<Arc>> adj(nodeCount);
  for (size_t i = 0; i < ends.size(); ++i) {
    const double w = weights[i];
    if (!std::isfinite(w) || w < 0.0) continue;
    const auto [a, b] = ends[i];
    adj[a].push_back({b, static_cast<uint32_t>(i), w});
    adj[b].push_back({a, static_cast<uint32_t>(i), w});
  }
  offsets_.assign(nodeCount + 1, 0);
  for (uint32_t v = 0; v < nodeCount; ++v) {
    std::sort(adj[v].begin(), adj[v].end(), [](const Arc& x, const Arc& y) {
      return std::tie(x.to, x.edge) < std::tie(y.to, y.edge);
    });
    offsets_[v + 1] = offsets_[v] + static_cast<uint32_t>(adj[v].size());
  }
  arcs_.reserve(offsets_.back());
  for (auto& list : adj) arcs_.insert(arcs_.end(), list.begin(), list.end());
}

std::vector<ShortestPath> dijkstra(const Graph& g, const std::vector<Source>& sources,
                                   const std::vector<uint32_t>& targets) {
  const uint32_t n = g.nodeCount();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
  std::vector<double> label(n, kInf);  // T labels, made permanent (P) when settled
  std::vector<uint32_t> prevNode(n, kNone), prevEdge(n, kNone);
  std::vector<char> settled(n, 0);

  using Entry = std::pair<double, uint32_t>;  // (label, node): ties go to the smaller node id
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  for (const Source& s : sources) {
    if (s.node < n && s.cost < label[s.node]) {
      label[s.node] = s.cost;
      heap.push({s.cost, s.node});
    }
  }

  size_t targetsLeft = targets.size();
  std::vector<char> isTarget(n, 0);
  for (uint32_t t : targets)
    if (t < n) isTarget[t] = 1;

  while (!heap.empty() && targetsLeft > 0) {
    const auto [d, v] = heap.top();
    heap.pop();
    if (settled[v] || d > label[v]) continue;  // stale heap entry
    settled[v] = 1;
    if (isTarget[v]) {
      isTarget[v] = 0;
      --targetsLeft;
    }
    for (const Graph::Arc* a = g.begin(v); a != g.end(v); ++a) {
      const double nd = d + a->weight;
      if (!settled[a->to] && nd < label[a->to]) {
        label[a->to] = nd;
        prevNode[a->to] = v;
        prevEdge[a->to] = a->edge;
        heap.push({nd, a->to});
      }
    }
  }

  std::vector<ShortestPath> out(targets.size());
  for (size_t i = 0; i < targets.size(); ++i) {
    const uint32_t t = targets[i];
    if (t >= n || !settled[t]) continue;
    ShortestPath& sp = out[i];
    sp.status = SearchStatus::Found;
    sp.cost = label[t];
    for (uint32_t v = t; v != kNone; v = prevNode[v]) {
      sp.nodes.push_back(v);
      if (prevEdge[v] != kNone) sp.edges.push_back(prevEdge[v]);
    }
    std::reverse(sp.nodes.begin(), sp.nodes.end());
    std::reverse(sp.edges.begin(), sp.edges.end());
  }
  return out;
}

}  // namespace uav::planner

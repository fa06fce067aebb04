#include "planner/roadmap/dijkstra.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <tuple>

namespace uav::planner {

Graph::Graph(uint32_t nodeCount, const std::vector<std::pair<uint32_t, uint32_t>>& ends,
             const std::vector<double>& weights) {
  assign(nodeCount, ends, weights);
}

void Graph::assign(uint32_t nodeCount, const std::vector<std::pair<uint32_t, uint32_t>>& ends,
                   const std::vector<double>& weights) {
  // Counting sort into the compact form (one allocation, not one list per node: at 300,000
  // edges the lists' allocations were most of a replan's graph rebuild), then each node's few
  // arcs sorted by (to, edge).
  auto usable = [&](size_t i) { return std::isfinite(weights[i]) && weights[i] >= 0.0; };
  offsets_.assign(static_cast<size_t>(nodeCount) + 1, 0);
  for (size_t i = 0; i < ends.size(); ++i) {
    if (!usable(i)) continue;
    ++offsets_[ends[i].first + 1];
    ++offsets_[ends[i].second + 1];
  }
  for (uint32_t v = 0; v < nodeCount; ++v) offsets_[v + 1] += offsets_[v];
  const uint32_t total = offsets_.back();
  arcs_.resize(total);
  // Each node's arcs placed from its end backwards (offsets_[v + 1] counts down to v's start,
  // no cursor array to allocate); the order within a node is the sort's below.
  for (size_t i = 0; i < ends.size(); ++i) {
    if (!usable(i)) continue;
    const auto [a, b] = ends[i];
    arcs_[--offsets_[a + 1]] = {b, static_cast<uint32_t>(i), weights[i]};
    arcs_[--offsets_[b + 1]] = {a, static_cast<uint32_t>(i), weights[i]};
  }
  // offsets_[v + 1] is now v's start: shift them back into place.
  std::copy(offsets_.begin() + 1, offsets_.end(), offsets_.begin());
  offsets_.back() = total;
  // A node has a handful of arcs: insertion sort, without std::sort's set-up per node (with
  // std::sort the sorts were 2.7 of the 6.7 ms of a 250,000-node graph). (to, edge) is a total
  // order: the result is std::sort's.
  const auto before = [](const Arc& x, const Arc& y) {
    return std::tie(x.to, x.edge) < std::tie(y.to, y.edge);
  };
  for (uint32_t v = 0; v < nodeCount; ++v) {
    Arc* first = arcs_.data() + offsets_[v];
    Arc* last = arcs_.data() + offsets_[v + 1];
    for (Arc* i = first + (first != last ? 1 : 0); i < last; ++i) {
      const Arc x = *i;
      Arc* j = i;
      for (; j > first && before(x, *(j - 1)); --j) *j = *(j - 1);
      *j = x;
    }
  }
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

#pragma once
/// Undirected Dijkstra (paper section 3.2) over a compact adjacency graph.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <vector>

namespace uav::planner {

/// An undirected weighted graph in compressed adjacency form. Infinite weights are not stored:
/// an edge through a kill zone simply does not exist for the search.
class Graph {
 public:
  struct Arc {
    uint32_t to;
    uint32_t edge;  ///< caller's edge id, reported back in the route
    double weight;  ///< >= 0, finite
  };
  /// Edge `id` as it is now: its ends and weight (non-finite or negative: left out).
  struct EdgeUpdate {
    uint32_t id;
    uint32_t a;
    uint32_t b;
    double weight;
  };

  /// Builds from an edge list. Edges with a non-finite or negative weight are skipped.
  /// `ends[i]` = {a, b} of edge i; `weights[i]` its weight.
  Graph(uint32_t nodeCount, const std::vector<std::pair<uint32_t, uint32_t>>& ends,
        const std::vector<double>& weights);
  /// The same graph as the constructor's, built into this one's storage: a planner that
  /// reweights after every threat change reuses its memory instead of faulting in new pages
  /// (at 375,000 edges a fresh graph was half of a pop-up radar's update).
  void assign(uint32_t nodeCount, const std::vector<std::pair<uint32_t, uint32_t>>& ends,
              const std::vector<double>& weights);
  /// Changes the graph into the one assign would build from the edge list after a change, given
  /// only what changed: `updates` (edge ids below edgeCount, each once) are the edges whose ends
  /// or weight may differ; edges from edgeCount on are gone; every other edge is as it was.
  /// nodeCount may grow, not shrink. A weight change is written into the edge's two arcs; an
  /// edge that appears, goes or moves its ends re-sorts the arcs of its end nodes (a node that
  /// outgrows its room is moved to the end of the storage). The result's arcs per node equal
  /// assign's, in the same order (tests/planner/dijkstra_test.cpp); the threat changes of a
  /// 375,000-edge roadmap touch a few percent of it.
  void patch(uint32_t nodeCount, uint32_t edgeCount, std::vector<EdgeUpdate> updates);

  uint32_t nodeCount() const { return static_cast<uint32_t>(first_.size()); }
  /// Edges as the last assign or patch was given them (kept and left-out ones).
  uint32_t edgeCount() const { return static_cast<uint32_t>(edgeEnds_.size()); }
  /// Arcs leaving node v, sorted by (to, edge) so the search order is deterministic.
  const Arc* begin(uint32_t v) const { return arcs_.data() + first_[v]; }
  const Arc* end(uint32_t v) const { return arcs_.data() + last_[v]; }

 private:
  static constexpr uint32_t kNoSlot = UINT32_MAX;
  /// Sorts node v's arcs by (to, edge) and records where each of its edges' arcs is.
  void sortAndRecordSlots(uint32_t v);

  std::vector<uint32_t> first_;  ///< per node: its arcs are arcs_[first_, last_)
  std::vector<uint32_t> last_;
  std::vector<uint32_t> capacity_;  ///< per node: room from first_ (patch grows into it)
  std::vector<Arc> arcs_;
  /// Per edge: its ends as given, and its arcs' places in arcs_ (kNoSlot: left out). slotA_ is
  /// the arc at ends.first, slotB_ the one at ends.second.
  std::vector<std::pair<uint32_t, uint32_t>> edgeEnds_;
  std::vector<uint32_t> slotA_, slotB_;
};

enum class SearchStatus { Found, Unreachable };

/// Result of a shortest-path search: a status, never a bare bool.
struct ShortestPath {
  SearchStatus status = SearchStatus::Unreachable;
  double cost = 0.0;            ///< sum of weights; meaningful only when Found
  std::vector<uint32_t> nodes;  ///< from a source to the target, inclusive
  std::vector<uint32_t> edges;  ///< edge ids along the route, nodes.size() - 1 of them
};

/// A source with an initial label: multi-source search lets the planner attach the APF
/// connectors' costs to their entry nodes and run one search for all of them.
struct Source {
  uint32_t node;
  double cost;
};

/// Dijkstra with a binary heap. Ties between equal labels are broken by the smaller node id,
/// and between equal-cost predecessors by the first settled, so results are deterministic.
/// Each target gets its own route; all targets are searched in one pass.
/// With `targetExtra` (one per target, or empty), for a caller that wants only the best of
/// label + targetExtra[i] over the targets (targetExtra[i] >= 0 the cost beyond targets[i]): the
/// search stops once every label left exceeds the best such total of a settled target. Every
/// target whose label is at most that total is found as without it; the others may be reported
/// unreachable.
std::vector<ShortestPath> dijkstra(const Graph& g, const std::vector<Source>& sources,
                                   const std::vector<uint32_t>& targets,
                                   const std::vector<double>& targetExtra = {});

/// The same search with each arc's weight asked of `weightOf(const Graph::Arc&)` when the search
/// first relaxes it (an arc into a settled node is never asked), and left out when that weight
/// is non-finite or negative: over a graph whose kept arcs are those with a usable weightOf, it
/// settles the same nodes in the same order and gives the same routes as dijkstra over the
/// graph built with those weights (tests/planner/edge_costing_test.cpp). Planner's costs when
/// reached run it over the roadmap's whole topology, costing an edge when the search reaches it.
/// `targetExtra`: empty, or as dijkstra's with it.
template <class WeightOf>
std::vector<ShortestPath> dijkstraWith(const Graph& g, WeightOf&& weightOf,
                                       const std::vector<Source>& sources,
                                       const std::vector<uint32_t>& targets,
                                       const std::vector<double>& targetExtra = {}) {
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
  std::vector<double> extraAt;  // per node: the least extra of a target there
  if (!targetExtra.empty()) {
    extraAt.assign(n, kInf);
    for (size_t i = 0; i < targets.size(); ++i)
      if (targets[i] < n) extraAt[targets[i]] = std::min(extraAt[targets[i]], targetExtra[i]);
  }
  double bestTotal = kInf;  // of a settled target, label + extra

  while (!heap.empty() && targetsLeft > 0) {
    const auto [d, v] = heap.top();
    heap.pop();
    if (settled[v] || d > label[v]) continue;  // stale heap entry
    if (d > bestTotal) break;                  // no target left can do better
    settled[v] = 1;
    if (isTarget[v]) {
      isTarget[v] = 0;
      --targetsLeft;
      // A little above: the caller adds the parts in its own order, which may round up.
      if (!extraAt.empty()) bestTotal = std::min(bestTotal, (d + extraAt[v]) * (1.0 + 1e-12));
    }
    for (const Graph::Arc* a = g.begin(v); a != g.end(v); ++a) {
      if (settled[a->to]) continue;
      const double w = weightOf(*a);
      if (!(std::isfinite(w) && w >= 0.0)) continue;
      const double nd = d + w;
      if (nd < label[a->to]) {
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

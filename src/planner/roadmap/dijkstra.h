#pragma once
/// Undirected Dijkstra (paper section 3.2) over a compact adjacency graph.
#include <cstdint>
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
std::vector<ShortestPath> dijkstra(const Graph& g, const std::vector<Source>& sources,
                                   const std::vector<uint32_t>& targets);

}  // namespace uav::planner

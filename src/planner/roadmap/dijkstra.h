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

  /// Builds from an edge list. Edges with a non-finite or negative weight are skipped.
  /// `ends[i]` = {a, b} of edge i; `weights[i]` its weight.
  Graph(uint32_t nodeCount, const std::vector<std::pair<uint32_t, uint32_t>>& ends,
        const std::vector<double>& weights);
  /// The same graph as the constructor's, built into this one's storage: a planner that
  /// reweights after every threat change reuses its memory instead of faulting in new pages
  /// (at 375,000 edges a fresh graph was half of a pop-up radar's update).
  void assign(uint32_t nodeCount, const std::vector<std::pair<uint32_t, uint32_t>>& ends,
              const std::vector<double>& weights);

  uint32_t nodeCount() const { return static_cast<uint32_t>(offsets_.size() - 1); }
  /// Arcs leaving node v, sorted by (to, edge) so the search order is deterministic.
  const Arc* begin(uint32_t v) const { return arcs_.data() + offsets_[v]; }
  const Arc* end(uint32_t v) const { return arcs_.data() + offsets_[v + 1]; }

 private:
  std::vector<uint32_t> offsets_;
  std::vector<Arc> arcs_;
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

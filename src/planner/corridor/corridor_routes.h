#pragma once
/// The search over a corridor graph (corridor_graph.h), which CorridorGraph::routes and
/// ::blocked ask: the start and the goal linked into their cells, a Dijkstra from each end, and
/// alternative routes through other nodes kept when they go round the kill discs another way.
/// Holds references to the graph's parts: it lives for one query.
#include <vector>

#include "planner/corridor/corridor_graph.h"

namespace uav::planner {

class CorridorSearch {
 public:
  explicit CorridorSearch(const CorridorGraph& graph);

  /// CorridorGraph::routes.
  std::vector<CorridorRoute> routes(const Vec2& start, const Vec2& goal, double k, size_t count,
                                    double slack) const;
  /// CorridorGraph::blocked.
  CorridorBlock blocked(const Vec2& start, const Vec2& goal) const;

 private:
  using Arc = CorridorGraph::Arc;
  using Link = CorridorGraph::Link;
  struct Dijkstra;  ///< one search from a set of links, stopped at a label limit

  std::vector<Link> links(const Vec2& p, int32_t cell, const Vec2* other) const {
    return g_.links(p, cell, other);
  }
  Polyline leaveCircle(const Vec2& p) const { return g_.leaveCircle(p); }

  const CorridorGraph& g_;
  // The graph's parts the search reads, under the graph's own names.
  const ThreatField& field_;
  const PowerDiagram& diagram_;
  const ThreatDensity& density_;
  const HomotopyChecker& homotopy_;
  const double clearance_;
  const std::vector<Vec2>& nodes_;
  const std::vector<std::vector<uint32_t>>& cellNodes_;
  const std::vector<Arc>& arcs_;
  const std::vector<uint32_t>& offsets_;
  const std::vector<uint32_t>& adjacency_;
};

}  // namespace uav::planner

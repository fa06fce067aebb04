#pragma once
/// A* on an 8-connected grid over the battlefield with the paper's cost: the comparison's first
/// baseline (docs/comparison.md), and the planning method "grid".
#include <cstddef>
#include <limits>
#include <string>

#include "planner/cost/edge_cost.h"
#include "planner/geometry.h"
#include "planner/grid_cells.h"
#include "planner/threat_field.h"

namespace uav::planner {

struct GridOptions {
  /// Wanted cell size, km. The field is cut into nx = round(width / cellKm) columns and
  /// ny = round(height / cellKm) rows (at least 1), so the cells tile it exactly.
  double cellKm = 20.0;
  /// Length whose share of the SAM term a move carries (moveCost); pass the planner's
  /// costPieceLength() so the grid is costed like the Voronoi planner's pieces.
  double samPieceKm = 100.0;
  /// false: plain Dijkstra (heuristic 0), the reference the tests compare A* with.
  bool astar = true;
};

struct GridResult {
  bool found = false;
  std::string reason;  ///< why not, when !found
  Polyline path;       ///< start, cell centres, goal (km)
  CostParts cost;      ///< the grid's own cost: sum of moveCost over the path's moves
  double total = std::numeric_limits<double>::infinity();  ///< cost.weighted(k)
  size_t expanded = 0;  ///< cells taken off the open list and closed: the search space used
  size_t cells = 0;     ///< nx * ny: the search space offered
  int nx = 0, ny = 0;
  double cellWidth = 0.0, cellHeight = 0.0;  ///< km
};

/// Least-cost path from start to goal over the grid. Nodes are cell centres; a node is usable
/// when its centre keeps outside every kill zone, a move (to one of the 8 neighbours) when its
/// segment does (ThreatField::radarMargin > 0). A move costs moveCost(...).weighted(k); the
/// heuristic (1 - k) * |centre - goal centre| is consistent (radar and SAM terms are >= 0), so
/// A* with a closed set is exact. Start and goal are joined to the centres of their own cells
/// by straight segments costed the same way; if such a join crosses a kill zone the search
/// fails (no other cell is tried). Deterministic: ties go to the smaller cell index.
GridResult planGrid(const ThreatField& field, const Vec2& start, const Vec2& goal, double k,
                    const GridOptions& options);

}  // namespace uav::planner

#pragma once
/// The corridor graph: a complete roadmap of the free space among the kill discs, over the power
/// diagram (power_diagram.h). Its nodes are portal points on the free stretches of the cells'
/// common edges; its arcs join two portal points of one cell by the shortest way past the cell's
/// disc on either side (detour.h), each costed by the threat density integral
/// (threat_density.h). Because inside a cell only its own disc can block, two points are joined
/// by a safe path in the battlefield if and only if they are joined in this graph (up to the
/// clearance `clearanceKm`), which makes the refined method and the fallbacks complete.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "planner/corridor/homotopy.h"
#include "planner/corridor/power_diagram.h"
#include "planner/cost/edge_cost.h"
#include "planner/cost/threat_density.h"
#include "planner/geometry.h"
#include "planner/threat_field.h"
#include "planner/threat_index.h"

namespace uav::planner {

struct RefinedParams;

/// One way from start to goal through the corridor graph.
struct CorridorRoute {
  Polyline path;       ///< start to goal, km; keeps at least clearanceKm() outside every kill zone
  CostParts cost;      ///< of `path`, by the density integral
  double total = 0.0;  ///< cost.weighted(k)
};

/// Why no route exists, for people: what closes the start or the goal off.
struct CorridorBlock {
  std::string reason;
  std::vector<std::string> enclosingThreats;  ///< ids of the kill zones around the cut-off point
};

class CorridorGraph {
 public:
  /// Builds the diagram, the portal points and every arc with its cost. `samPieceKm` is the
  /// planner's piece length (the SAM share of the fine yardstick). `field` must outlive the graph.
  CorridorGraph(const ThreatField& field, double samPieceKm, const RefinedParams& params);

  const PowerDiagram& diagram() const { return diagram_; }
  const ThreatDensity& density() const { return density_; }
  /// Smallest distance kept from a kill circle by arcs, km (a millionth of the field's diagonal).
  double clearanceKm() const { return clearance_; }
  size_t nodeCount() const { return nodes_.size(); }
  size_t arcCount() const { return arcs_.size(); }
  const std::vector<Vec2>& nodes() const { return nodes_; }

  /// Routes from start to goal at weight k: the cheapest first, then up to `count - 1` more,
  /// each in a homotopy class of its own (another way round the kill discs), cheapest first
  /// among those within `slack` of the best (total at most (1 + slack) times the best). Empty
  /// when no safe path joins them. A start or goal exactly on a kill circle is allowed: the
  /// route leaves (or reaches) it straight along the radius.
  std::vector<CorridorRoute> routes(const Vec2& start, const Vec2& goal, double k, size_t count,
                                    double slack = 0.5) const;

  /// What cuts the goal off from the start (call when routes() is empty).
  CorridorBlock blocked(const Vec2& start, const Vec2& goal) const;

  /// The polyline of arc i (for figures and tests).
  Polyline arcPath(size_t i) const;

 private:
  struct Arc {
    uint32_t a, b;          ///< node ids
    uint32_t first, count;  ///< the arc's points in points_, from a to b
    CostParts cost;
  };
  /// An arc from a free point (start or goal) to a node, or between start and goal.
  struct Link {
    uint32_t node;  ///< node id; UINT32_MAX for a start-goal link
    Polyline path;  ///< from the point to the node (or to the goal)
    CostParts cost;
  };
  friend class CorridorSearch;  // routes() and blocked() (corridor_routes.h)

  void addPortals();
  void addArcs();
  /// Every safe detour from p to each node of cell `cell` (and to `other` if given).
  std::vector<Link> links(const Vec2& p, int32_t cell, const Vec2* other) const;
  /// The safe detours from u to v past the disc of `cell`, one per side.
  std::vector<Polyline> detours(const Vec2& u, const Vec2& v, int32_t cell) const;
  bool safe(const Polyline& path) const;
  double pieceFor(int32_t cell, const Polyline& path) const;
  /// Cost of a path by Simpson's rule on pieces of equal arc length, at most `pieceKm`, along
  /// the whole polyline (not per segment: a wrap round a disc has a vertex every 10 degrees,
  /// and one piece per segment costed it several times over, for a ranking no better: the 81
  /// comparison cases keep their routes bit for bit); the densities at its two ends may be
  /// given (a node's density serves all its arcs).
  CostParts arcCost(const Polyline& path, double pieceKm, const DensityValue* first,
                    const DensityValue* last) const;
  /// The start side of a point on (or within the clearance of) a kill circle: the point, moved
  /// out along the radius to twice the clearance. Empty when p is well clear.
  Polyline leaveCircle(const Vec2& p) const;

  const ThreatField& field_;
  ThreatIndex index_;  ///< reach 0: exact kill-zone checks
  PowerDiagram diagram_;
  ThreatDensity density_;
  HomotopyChecker homotopy_;
  double clearance_ = 0.0;
  size_t portalPoints_ = 3;
  size_t threads_ = 0;  ///< of the build (RefinedParams::threads): the same graph for any number
  std::vector<Vec2> nodes_;
  std::vector<DensityValue> nodeDensity_;
  std::vector<std::vector<uint32_t>> cellNodes_;  ///< node ids on each cell's sides
  std::vector<uint32_t> nodePortal_;              ///< which free stretch each node lies on
  std::vector<Vec2> points_;                      ///< the arcs' polylines, concatenated
  std::vector<Arc> arcs_;
  std::vector<uint32_t> offsets_;  ///< CSR: arcs at node v are adjacency_[offsets_[v]..[v + 1]]
  std::vector<uint32_t> adjacency_;
};

}  // namespace uav::planner

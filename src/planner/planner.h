#pragma once
/// The paper's planner: APF connector + Dijkstra over the weighted Voronoi roadmap + APF
/// connector. Geometry in, plan out; knows nothing of time, files or rendering.
#include <vector>

#include "planner/apf.h"
#include "planner/dijkstra.h"
#include "planner/edge_cost.h"
#include "planner/plan.h"
#include "planner/threat_field.h"
#include "planner/voronoi_roadmap.h"

namespace uav::planner {

struct PlannerParams {
  double k = 0.5;  ///< equation (4) weight in [0, 1]: 1 fears threats, 0 saves fuel
  ApfParams apf;
  /// Roadmap edges tried as entry (and as exit) corridors, nearest first. Each is joined at its
  /// point nearest the start (goal); the chosen pair is the one of least total cost:
  /// connector + route + connector, not merely the nearest point.
  size_t connectorCandidates = 8;
  /// Arc length of the pieces a connector is costed in, km; 0 = the roadmap's mean edge
  /// length, so a connector is costed like the edges it competes with.
  double connectorPiece = 0.0;
  /// Also consider one APF leg straight from start to goal. Off by default: the paper always
  /// routes along the Voronoi edges; with no roadmap edges at all it is used regardless.
  bool allowDirect = false;
};

/// Holds the roadmap and its per-edge cost parts for one threat field, so a change of k or
/// of start and goal replans without rebuilding the Voronoi diagram.
class Planner {
 public:
  Planner(ThreatField field, PlannerParams params);

  const ThreatField& field() const { return field_; }
  const PlannerParams& params() const { return params_; }
  const VoronoiRoadmap& roadmap() const { return roadmap_; }
  /// Cost parts of roadmap edge i (lethal edges included, flagged).
  const std::vector<CostParts>& edgeCosts() const { return edgeCosts_; }
  /// The threats' convex hull (counter-clockwise), the "threat region" of NOTES.md.
  const Polyline& threatRegion() const { return hull_; }
  bool insideThreatRegion(const Vec2& p) const;
  /// Arc length of the pieces a connector (or any flown polyline) is costed in, km.
  double costPieceLength() const { return pieceLength_; }

  /// Changes k (combat intention): reweights the graph, keeps roadmap and edge cost parts.
  void setWeight(double k);

  /// Plans from start to goal. initialHeading (rad) is the UAV's heading at the start, which
  /// the first connector must respect; NaN leaves it free.
  Plan plan(const Vec2& start, const Vec2& goal, double initialHeading = NAN) const;

 private:
  /// An APF connector that joins a point to roadmap edge `edge` at `join`.
  struct Connector {
    uint32_t edge;
    Vec2 join;
    ApfResult apf;
    CostParts cost;  ///< of the APF leg alone
    CostParts toA;   ///< of the edge piece from join to the edge's node a
    CostParts toB;   ///< of the edge piece from join to node b
  };
  std::vector<Connector> connectors(const Vec2& point, bool fromPoint, double heading) const;
  std::vector<uint32_t> nearestEdges(const Vec2& p) const;

  ThreatField field_;
  PlannerParams params_;
  VoronoiRoadmap roadmap_;
  std::vector<CostParts> edgeCosts_;
  size_t safeEdgeCount_ = 0;
  ThreatIndex index_;  ///< of field_, reach rho0: the APF walks' force and kill-zone checks
  Polyline hull_;
  double pieceLength_ = 100.0;
  Graph graph_{0, {}, {}};
};

}  // namespace uav::planner

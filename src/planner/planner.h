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
  /// Roadmap nodes tried as entry (and as exit) points, nearest first. The chosen pair is the
  /// one of least total cost: connector + route + connector, not merely the nearest node.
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

  /// Changes k (combat intention): reweights the graph, keeps roadmap and edge cost parts.
  void setWeight(double k);

  /// Plans from start to goal. initialHeading (rad) is the UAV's heading at the start, which
  /// the first connector must respect; NaN leaves it free.
  Plan plan(const Vec2& start, const Vec2& goal, double initialHeading = NAN) const;

 private:
  struct Connector {
    uint32_t node;
    ApfResult apf;
    CostParts cost;
  };
  std::vector<Connector> connectors(const Vec2& from, const Vec2& to, bool towardsGraph,
                                    double heading) const;
  std::vector<uint32_t> nearestNodes(const Vec2& p) const;

  ThreatField field_;
  PlannerParams params_;
  VoronoiRoadmap roadmap_;
  std::vector<CostParts> edgeCosts_;
  std::vector<char> nodeUsable_;  ///< node has at least one non-lethal edge
  Polyline hull_;
  double pieceLength_ = 100.0;
  Graph graph_{0, {}, {}};
};

}  // namespace uav::planner

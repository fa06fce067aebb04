#pragma once
/// The yardsticks every method of the comparison is judged by (docs/comparison.md).
#include "planner/edge_cost.h"
#include "planner/geometry.h"
#include "planner/threat_field.h"

namespace uav::compare {

using planner::CostParts;
using planner::Polyline;
using planner::ThreatField;
using planner::Vec2;

/// Cost of flying the straight move [a, b] as the baselines see it: fuel and radar exactly as
/// segmentCost gives them, the SAM term of equation (2) scaled by (|ab| / samPieceKm). Equation
/// (2) is one sum per segment whatever its length, so without the scaling a path cut into many
/// short moves would pay many SAM terms; scaled, a move carries its share of a segment of
/// samPieceKm, the length the planner costs its connectors and edge pieces in
/// (Planner::costPieceLength()). Lethal (weighted() infinite) when the move comes within r0 of
/// a radar.
CostParts moveCost(const ThreatField& field, const Vec2& a, const Vec2& b, double samPieceKm);

/// The same cost summed over a polyline whose segments are each cut into ceil(L / stepKm)
/// equal moves: a fine-grained reading of the paper's cost (its three-point rule converges on
/// the radar integral as the moves shrink). A second yardstick, independent of how a method
/// cut its own path.
CostParts fineCost(const ThreatField& field, const Polyline& path, double samPieceKm,
                   double stepKm = 1.0);

/// What is reported for every path.
struct PathMetrics {
  bool found = false;
  double J = 0.0;       ///< common yardstick: polylineCost(field, path, pieceLength).weighted(k)
  double Jfine = 0.0;   ///< fineCost(field, path, pieceLength).weighted(k)
  double length = 0.0;  ///< km
  double margin = 0.0;  ///< smallest radar margin along the path, km (must be > 0)
};

/// found = path has >= 2 points, starts at start, ends at goal and keeps out of every kill zone
/// (margin > 0); the other fields are filled whenever the path has >= 2 points.
PathMetrics evaluatePath(const ThreatField& field, const Polyline& path, const Vec2& start,
                         const Vec2& goal, double pieceLength, double k);

}  // namespace uav::compare

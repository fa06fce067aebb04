#pragma once
/// The one yardstick every method is judged by (docs/comparison.md, "J_fine"): a path cut into
/// moves of at most 1 km, each costed by the paper's rule for a segment.
#include "planner/cost/edge_cost.h"
#include "planner/geometry.h"
#include "planner/plan.h"
#include "planner/threat_field.h"

namespace uav::planner {

/// Cost of flying the straight move [a, b]: fuel and radar exactly as segmentCost gives them,
/// the SAM term of equation (2) scaled by |ab| / samPieceKm. Equation (2) is one sum per segment
/// whatever its length, so without the scaling a path cut into many short moves would pay many
/// SAM terms; scaled, a move carries its share of a segment of samPieceKm, the length the
/// planner costs its connectors and edge pieces in (Planner::costPieceLength()). Lethal
/// (weighted() infinite) when the move comes within r0 of a radar.
CostParts moveCost(const CostModel& model, const Vec2& a, const Vec2& b, double samPieceKm);
inline CostParts moveCost(const ThreatField& field, const Vec2& a, const Vec2& b,
                          double samPieceKm) {
  return moveCost(CostModel{field}, a, b, samPieceKm);
}

/// moveCost summed over a polyline whose segments are each cut into ceil(L / stepKm) equal
/// moves: a fine-grained reading of the paper's cost (its three-point rule converges on the
/// radar integral as the moves shrink), independent of how a method cut its own path.
CostParts fineCost(const CostModel& model, const Polyline& path, double samPieceKm,
                   double stepKm = 1.0);
/// The same with the exact loops over `field`.
inline CostParts fineCost(const ThreatField& field, const Polyline& path, double samPieceKm,
                          double stepKm = 1.0) {
  return fineCost(CostModel{field}, path, samPieceKm, stepKm);
}

/// Sets costFine of every part of a found plan, and of the plan (the parts' sum).
void addFineCost(const CostModel& model, double samPieceKm, Plan& plan);
inline void addFineCost(const ThreatField& field, double samPieceKm, Plan& plan) {
  addFineCost(CostModel{field}, samPieceKm, plan);
}

}  // namespace uav::planner

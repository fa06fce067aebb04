#pragma once
/// The yardsticks every method of the comparison is judged by (docs/comparison.md).
#include "planner/cost/edge_cost.h"
#include "planner/fine_cost.h"
#include "planner/geometry.h"
#include "planner/threat_field.h"

namespace uav::compare {

using planner::CostParts;
using planner::Polyline;
using planner::ThreatField;
using planner::Vec2;

// The yardstick itself (moveCost, fineCost) is the planner's: planner/fine_cost.h.
using planner::fineCost;
using planner::moveCost;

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

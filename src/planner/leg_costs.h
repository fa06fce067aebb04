#pragma once
/// Estimated costs between many points at once, for a team's allocation (team/allocation.h):
/// one search over the roadmap per point rather than a plan per pair of points.
#include <cmath>
#include <cstddef>
#include <vector>

#include "planner/geometry.h"

namespace uav::planner {

class Planner;

/// One leg's estimate: its J at the planner's k, and the length of the way that gives it.
struct LegEstimate {
  double cost = INFINITY;      ///< J (weighted cost parts); INFINITY where no way is found
  double lengthKm = INFINITY;  ///< of the way of least J
};

/// legs[i][j]: the estimate for flying from points[i] to points[j]: the cheaper of the straight
/// segment (when it keeps outside every kill zone) and a join to one of the `joins` roadmap
/// nodes nearest each end (straight, costed as connectors are) with the roadmap's route
/// between. {0, 0} on the diagonal. The planned leg (APF connectors, the method's own path)
/// costs about as much; the allocation needs the ranking, the chosen legs are then planned by
/// the scenario's method.
std::vector<std::vector<LegEstimate>> legEstimates(const Planner& planner,
                                                   const std::vector<Vec2>& points,
                                                   size_t joins = 4);

}  // namespace uav::planner

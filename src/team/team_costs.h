#pragma once
/// The allocation's leg costs from the planner (docs/teams.md): for UAVs at their starts and the
/// targets, one search over the planner's roadmap per point (planner::legEstimates), not a plan
/// per pair.
#include <vector>

#include "planner/geometry.h"
#include "team/allocation.h"

namespace uav::planner {
class Planner;
}

namespace uav::team {

/// A UAV as the allocation sees it: where it starts and how fast it flies.
struct TeamMember {
  planner::Vec2 start = planner::Vec2::Zero();
  double speedKmPerS = 0.25;
};

/// Leg costs for `team` and `targets` on the planner's field: J at the planner's k for
/// total_cost (the same for every UAV but the start), the flight time in s (the way's length
/// over the UAV's speed) for makespan.
LegCosts teamLegCosts(const planner::Planner& planner, const std::vector<TeamMember>& team,
                      const std::vector<planner::Vec2>& targets, Objective objective);

}  // namespace uav::team

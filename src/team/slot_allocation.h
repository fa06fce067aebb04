#pragma once
/// Allocation when targets need several UAVs at once (docs/teams.md): a target that needs r
/// UAVs is r attack slots, the allocation's targets, and no UAV may take two slots of one
/// target. The allocation methods know nothing of that rule: the legs between a target's own
/// slots cost infinity, and a UAV still given two slots of one target (with another target
/// between) keeps the first and the others move to the UAV whose route they raise least.
#include <string>
#include <vector>

#include "team/allocation.h"

namespace uav::team {

enum class AllocationMethod { Auto, Exact, Fast };

struct SlotAllocation {
  Allocation allocation;  ///< routes in slot indices, no UAV with two slots of one target
  std::string method;     ///< "exact" or "fast": what was run
};

/// Allocates the slots (slotTarget[s]: the target of slot s) on `costs`, whose legs between
/// two slots of one target must be infinite. Exact asks for allocateExact, which is used while
/// the slots are at most kExactMaxTargets (past that, fast); Auto is team::allocate.
SlotAllocation allocateSlots(const LegCosts& costs, const std::vector<int>& slotTarget,
                             Objective objective, AllocationMethod method);

}  // namespace uav::team

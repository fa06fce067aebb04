#pragma once
// A team's World as Python reads it (docs/python.md, "A team"): its UAVs, targets, allocations
// and separation now, as dicts keyed like the team's summary.json and allocations.json.
#include <pybind11/pybind11.h>

#include "team/team_world.h"

namespace uav::python {

/// [{'id', 'status', 'status_reason', 'position_km', 'heading_deg', 'speed_km_s', 'route',
/// 'distance_flown_km'}, ...]: cheap (no track; World.track(uav) gives one).
pybind11::list teamUavList(const team::TeamWorld& w);
/// The lone World's target keys, and 'present', 'required_uavs', 'attacked_by'.
pybind11::list teamTargetList(const team::TeamWorld& w);
/// allocations.json's list: every re-decision with its cause, costs and routes.
pybind11::object allocationList(const team::TeamWorld& w);
/// {'min_km', 'at_s', 'uavs', 'wanted_km', 'conflicts'} of the flown tracks so far.
pybind11::dict separationDict(const team::TeamWorld& w);

/// The index into the team of the UAV whose id is `uav`: TypeError when it is not a str,
/// ValueError listing the ids when no UAV has it. Reads only the scenario (never changed by a
/// step), so it may run before the World is claimed.
size_t uavArgument(const sim::Scenario& team, pybind11::handle uav);

}  // namespace uav::python

#pragma once
// A flown track as a NumPy structured array with track.csv's columns at full precision: the
// lone UAV's World.track() and each team UAV's World.track(uav) alike.
#include <pybind11/pybind11.h>

#include <vector>

#include "scenario/scenario.h"
#include "sim/recording.h"

namespace uav::python {

/// Fields time_s, x_km, y_km, heading_deg (float64), target (the id attacked, '' once none is
/// left; an index into `targets`) and plan_id (int32), one row per sample.
pybind11::object trackArray(const std::vector<sim::TrackSample>& track,
                            const std::vector<sim::TargetSpec>& targets);

}  // namespace uav::python

#pragma once
// uavsim.plan: one plan from a scenario's start to a target.
#include <pybind11/pybind11.h>

namespace uav::python {

/// Adds plan to the module.
void bindPlan(pybind11::module_& m);

}  // namespace uav::python

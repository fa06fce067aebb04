#pragma once
// uavsim.Scenario, uavsim.load_scenario and Scenario.from_dict.
#include <pybind11/pybind11.h>

#include "scenario/scenario.h"

namespace uav::python {

/// Adds class Scenario and load_scenario to the module.
void bindScenario(pybind11::module_& m);

/// The scenario `obj` is, or TypeError naming the argument `name` when it is not a
/// uavsim.Scenario (the reference lives as long as obj).
const sim::Scenario& scenarioArgument(pybind11::handle obj, const char* name);

}  // namespace uav::python

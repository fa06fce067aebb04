#pragma once
// uavsim.World: the time-stepped mission of a lone UAV or of a team (py_world.h), one call at a
// time (a second thread gets a RuntimeError instead of a corrupted world), each long call
// interruptible by Ctrl-C.
#include <pybind11/pybind11.h>

#include <functional>

#include "sim/world.h"

namespace uav::python {

/// Adds class World to the module.
void bindWorld(pybind11::module_& m);

/// When `obj` is a uavsim.World: calls f with its world, holding the World for the call named
/// `call` (RuntimeError when it is busy), and returns true; false when obj is not a World.
/// NotImplementedError for a team's World (the exports read one UAV's run).
bool withWorld(pybind11::handle obj, const char* call,
               const std::function<void(const sim::World&)>& f);

}  // namespace uav::python

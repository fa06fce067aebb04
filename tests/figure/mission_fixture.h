#pragma once
// Worlds advanced to fixed times, for figure tests. Tests run from the source root.
#include <string>

#include "scenario/scenario.h"
#include "sim/world.h"

namespace uav::testing {

/// The world of `scenarioPath` stepped until `timeS` (or its end).
inline sim::World worldAt(const std::string& scenarioPath, double timeS) {
  sim::World w(sim::loadScenario(scenarioPath));
  while (!w.done() && w.time() < timeS - 1e-9) w.step();
  return w;
}

/// The world of `scenarioPath` run to its end.
inline sim::World finishedWorld(const std::string& scenarioPath) {
  sim::World w(sim::loadScenario(scenarioPath));
  w.run();
  return w;
}

}  // namespace uav::testing

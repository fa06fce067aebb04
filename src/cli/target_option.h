#pragma once
// The --target option of `plan` and `sweep`: a 1-based target number checked against the file.
#include <string>

#include "sim/scenario.h"

namespace uav::cli {

/// Target number `oneBased` of the scenario loaded from `file`. Throws sim::ScenarioError (exit
/// status 2, the message naming the file and the field) when the scenario has no such target.
inline const sim::TargetSpec& targetOption(const sim::Scenario& sc, const std::string& file,
                                           int oneBased) {
  if (oneBased < 1 || oneBased > static_cast<int>(sc.targets.size())) {
    throw sim::ScenarioError({file + ": targets: --target " + std::to_string(oneBased) +
                              " but the scenario has " + std::to_string(sc.targets.size()) +
                              " target(s)"});
  }
  return sc.targets[oneBased - 1];
}

}  // namespace uav::cli

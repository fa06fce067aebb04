#pragma once
// The --method option of `plan`, `sweep`, `run`, `render` and `view`: which planning method
// answers, overriding the scenario's planner.method.
#include <CLI/CLI.hpp>
#include <string>

#include "planner/method.h"
#include "scenario/scenario.h"

namespace uav::cli {

inline void addMethodOption(CLI::App& cmd, std::string& method) {
  cmd.add_option("--method", method,
                 "Planning method: " + planner::methodNameList() +
                     " (`uavsim methods` describes them; default: the scenario's "
                     "planner.method, itself paper by default)")
      ->check(CLI::IsMember(planner::methodNames()));
}

/// Sets the scenario's method when the option was given.
inline void applyMethod(const std::string& method, sim::Scenario& sc) {
  if (method.empty()) return;
  sc.planner.method = *planner::parseMethod(method);
  sim::checkMethodSettings(sc.planner.method, sc, "--method");
}

}  // namespace uav::cli

#pragma once
// The --target option of `plan`, `sweep` and `compare`: a 1-based target number, checked against
// the scenario once it is loaded.
#include <CLI/CLI.hpp>
#include <string>

#include "cli/option_checks.h"
#include "scenario/scenario.h"

namespace uav::cli {

/// Adds --target; its text is checked by targetOption (the range depends on the scenario).
inline void addTargetOption(CLI::App& cmd, std::string& target) {
  cmd.add_option("--target", target, "Target number, 1-based (default 1)")->type_name("INT");
}

/// The scenario's target numbered `text`. Throws OptionError (exit status 2) otherwise: "--target
/// must be a target number from 1 to 3 (the scenario has 3 targets), got 4".
inline const sim::TargetSpec& targetOption(const sim::Scenario& sc, const std::string& text) {
  const size_t n = sc.targets.size();
  NumberRule rule = NumberRule::wholeFrom(1, int64_t(n), "a target number");
  rule.note = "(the scenario has " + std::to_string(n) + (n == 1 ? " target)" : " targets)");
  return sc.targets[size_t(parseNumber("--target", text, rule)) - 1];
}

}  // namespace uav::cli

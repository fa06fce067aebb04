// `uavsim validate SCENARIO...`: checks files and reports every problem of each.
#include <iostream>

#include "cli/commands.h"
#include "sim/scenario.h"

namespace uav::cli {

Runner addValidateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("validate", "Check scenario files and report every problem");
  auto files = std::make_shared<std::vector<std::string>>();
  cmd->add_option("scenario", *files, "Scenario JSON file(s)")->required();
  return [files]() {
    int status = kOk;
    for (const std::string& file : *files) {
      try {
        const sim::Scenario sc = sim::loadScenario(file);
        std::cout << file << ": ok (" << sc.threats.radars.size() << " radars, "
                  << sc.threats.sams.size() << " SAM sites, " << sc.targets.size() << " targets, "
                  << sc.events.size() << " events)\n";
      } catch (const sim::ScenarioError& e) {
        for (const std::string& p : e.problems()) std::cerr << p << "\n";
        status = kBadInput;
      }
    }
    return status;
  };
}

}  // namespace uav::cli

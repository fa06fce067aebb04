// `uavsim validate SCENARIO...`: checks files and reports every problem of each.
#include <algorithm>
#include <iostream>

#include "cli/commands.h"
#include "cli/option_checks.h"
#include "scenario/scenario.h"

namespace uav::cli {

void printProblems(const std::vector<std::string>& problems, std::ostream& out) {
  const size_t shown = std::min(problems.size(), kMaxProblemLines);
  for (size_t i = 0; i < shown; ++i) out << problems[i] << "\n";
  if (problems.size() > shown) {
    // The file's name starts every line: the summary line says whose problems these are.
    const std::string& first = problems.front();
    const size_t colon = first.find(": ");
    const std::string source = colon == std::string::npos ? "uavsim" : first.substr(0, colon);
    out << source << ": ... and " << problems.size() - shown << " more problems ("
        << problems.size() << " in all; the first " << shown << " are shown)\n";
  }
}

Runner addValidateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("validate", "Check scenario files and report every problem");
  auto files = std::make_shared<std::vector<std::string>>();
  addPathOption(*cmd, "scenario", *files, "Scenario JSON file(s)")->required();
  return [files]() {
    int status = kOk;
    for (const std::string& file : *files) {
      try {
        const sim::Scenario sc = sim::loadScenario(file);
        std::cout << file << ": ok ("
                  << (sc.isTeam ? "a team of " + std::to_string(sc.uavs.size()) +
                                      (sc.uavs.size() == 1 ? " UAV, " : " UAVs, ")
                                : std::string())
                  << sc.threats.radars.size() << " radars, " << sc.threats.sams.size()
                  << " SAM sites, " << sc.targets.size() << " targets, " << sc.events.size()
                  << " events)\n";
      } catch (const io::InputError& e) {
        printProblems(e.problems(), std::cerr);
        status = kBadInput;
      }
    }
    return status;
  };
}

}  // namespace uav::cli

// `uavsim generate FAMILY --out DIR --count N --seed S`: a seeded random scenario family written
// as ordinary scenario files, FAMILY-sSEED-00000.json, ... (docs/campaigns.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "campaign/scenario_family.h"
#include "cli/commands.h"
#include "io/atomic_file.h"
#include "planner/method.h"
#include "sim/scenario.h"

namespace uav::cli {

namespace {

/// "MIN,MAX" or one number for both.
bool parseRange(const std::string& text, double& lo, double& hi) {
  char comma = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%lf%c%lf%c", &lo, &comma, &hi, &rest) == 3 && comma == ',')
    return true;
  if (std::sscanf(text.c_str(), "%lf%c", &lo, &rest) == 1) {
    hi = lo;
    return true;
  }
  return false;
}

}  // namespace

Runner addGenerateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "generate", "Write a seeded random scenario family: the same seed, the same files");
  struct Options {
    campaign::FamilySpec spec;
    std::string out;
    std::string killRadius;
    std::string targets = "1,3";
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("family", opt->spec.family, "uniform or clustered threat fields")
      ->required()
      ->check(CLI::IsMember(campaign::familyNames()));
  cmd->add_option("--out", opt->out, "Output folder (created if missing)")->required();
  cmd->add_option("--count", opt->spec.count, "Scenarios to write (default 10)");
  cmd->add_option("--seed", opt->spec.seed, "Seed of the family (default 1)");
  cmd->add_option("--size-km", opt->spec.sizeKm, "Side of the square battlefield, km (default 1000)");
  cmd->add_option("--radars", opt->spec.radars, "Radars per scenario (default 20)");
  cmd->add_option("--sams", opt->spec.sams, "SAM sites per scenario (default 4)");
  cmd->add_option("--kill-radius-km", opt->killRadius,
                  "Radar kill radius MIN,MAX in km (default 3 % to 6 % of the size)");
  cmd->add_option("--targets", opt->targets, "Targets per scenario MIN,MAX, 1..5 (default 1,3)");
  cmd->add_option("--moves", opt->spec.moves, "Moves per target, at most (default 1)");
  cmd->add_option("--popups", opt->spec.popups, "Pop-up radars per mission (default 0)");
  cmd->add_option("--method", opt->spec.method, "planner.method of the scenarios (default: none, paper)")
      ->check(CLI::IsMember(planner::methodNames()));
  cmd->add_flag("--quiet", opt->quiet, "Print nothing on success");

  return [opt]() {
    campaign::FamilySpec& spec = opt->spec;
    sim::json::Problems problems("uavsim generate");
    double lo = 0, hi = 0;
    if (!opt->killRadius.empty()) {
      if (parseRange(opt->killRadius, lo, hi)) {
        spec.killRadiusMinKm = lo;
        spec.killRadiusMaxKm = hi;
      } else {
        problems.add("kill_radius_km", "expected MIN,MAX in km, got \"" + opt->killRadius + "\"");
      }
    }
    if (parseRange(opt->targets, lo, hi) && lo == std::floor(lo) && hi == std::floor(hi)) {
      spec.targetsMin = int(std::clamp(lo, -1.0, 1e6));
      spec.targetsMax = int(std::clamp(hi, -1.0, 1e6));
    } else {
      problems.add("targets", "expected MIN,MAX whole numbers, got \"" + opt->targets + "\"");
    }
    campaign::checkFamily(spec, "", problems);
    // Every scenario is generated and loaded back before the first is written: a family too
    // dense to place its targets in leaves no files behind.
    for (int i = 0; problems.empty() && i < spec.count; ++i) {
      try {
        (void)sim::parseScenario(campaign::generateScenario(spec, i).dump(),
                                 campaign::scenarioName(spec, i));
      } catch (const sim::ScenarioError& e) {
        for (const std::string& p : e.problems()) problems.addGeneral(p);
      } catch (const std::exception& e) {
        problems.addGeneral(e.what());
      }
    }
    if (!problems.empty()) throw sim::ScenarioError(problems.list());
    io::ensureDirectory(opt->out);
    for (int i = 0; i < spec.count; ++i) {
      io::writeFileAtomically(opt->out + "/" + campaign::scenarioName(spec, i) + ".json",
                              campaign::scenarioText(campaign::generateScenario(spec, i)));
    }
    if (!opt->quiet)
      std::cout << "wrote " << spec.count << " " << spec.family << " scenarios to " << opt->out
                << "/" << campaign::scenarioName(spec, 0) << ".json ...\n";
    return int(kOk);
  };
}

}  // namespace uav::cli

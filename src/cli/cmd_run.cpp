// `uavsim run SCENARIO --out DIR`: runs the mission headlessly and writes its record.
#include <iostream>

#include "cli/commands.h"
#include "sim/scenario.h"
#include "sim/summary.h"
#include "sim/world.h"

namespace uav::cli {

Runner addRunCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Run a scenario headlessly; write summary.json and track.csv");
  struct Options {
    std::string scenario;
    std::string out;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("scenario", opt->scenario, "Scenario JSON file")->required();
  cmd->add_option("--out", opt->out, "Output folder (created if missing)")->required();
  cmd->add_flag("--quiet", opt->quiet, "Print nothing on success");

  return [opt]() {
    sim::World world(sim::loadScenario(opt->scenario));
    world.run();
    sim::writeRunOutputs(world, opt->out);
    if (!opt->quiet) {
      int hits = 0;
      for (const sim::TargetState& t : world.targets()) hits += t.hit ? 1 : 0;
      std::cout << world.scenario().name << ": " << toString(world.outcome()) << " after " << world.time()
                << " s (" << world.steps() << " steps), " << hits << "/" << world.targets().size()
                << " targets hit, " << world.recording().replans.size() << " plans; wrote " << opt->out
                << "/summary.json and track.csv\n";
    }
    return int(world.outcome() == sim::Outcome::AllTargetsHit ? kOk : kFailed);
  };
}

}  // namespace uav::cli

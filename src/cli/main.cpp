// uavsim: UAV path planning against threats and moving targets (see README.md).
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "cli/commands.h"
#include "io/atomic_file.h"
#include "scenario/scenario.h"
#include "uavsim_version.h"

int main(int argc, char** argv) {
  CLI::App app{"uavsim: Voronoi/Dijkstra/APF path planning for a UAV attacking moving targets"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "uavsim " UAVSIM_VERSION);

  const std::vector<std::pair<std::string, uav::cli::Runner>> commands = {
      {"plan", uav::cli::addPlanCommand(app)},
      {"validate", uav::cli::addValidateCommand(app)},
      {"run", uav::cli::addRunCommand(app)},
      {"render", uav::cli::addRenderCommand(app)},
      {"sweep", uav::cli::addSweepCommand(app)},
      {"view", uav::cli::addViewCommand(app)},
      {"compare", uav::cli::addCompareCommand(app)},
      {"generate", uav::cli::addGenerateCommand(app)},
      {"campaign", uav::cli::addCampaignCommand(app)},
      {"report", uav::cli::addReportCommand(app)},
      {"export", uav::cli::addExportCommand(app)},
      {"import-threats", uav::cli::addImportThreatsCommand(app)},
      {"methods", uav::cli::addMethodsCommand(app)},
      {"allocate", uav::cli::addAllocateCommand(app)},
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "uavsim: " << e.what() << " (see uavsim --help)\n";
    return uav::cli::kBadInput;
  }

  try {
    for (const auto& [name, run] : commands)
      if (app.got_subcommand(name)) return run();
  } catch (const uav::io::InputError& e) {
    uav::cli::printProblems(e.problems(), std::cerr);
    return uav::cli::kBadInput;
  } catch (const uav::io::OutputError& e) {  // --out, --video, ...: cannot be written
    std::cerr << "uavsim: " << e.what() << "\n";
    return uav::cli::kBadInput;
  } catch (const CLI::Error& e) {  // an option whose value is checked after parsing
    std::cerr << "uavsim: " << e.what() << "\n";
    return uav::cli::kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "uavsim: error: " << e.what() << "\n";
    return uav::cli::kFailed;
  }
  return uav::cli::kBadInput;
}

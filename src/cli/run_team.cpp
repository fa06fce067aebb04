#include "cli/run_team.h"

#include <iostream>

#include "cli/commands.h"
#include "cli/interrupt.h"
#include "figure/team_scene.h"
#include "geo/run_record.h"
#include "io/atomic_file.h"
#include "render/figure_renderer.h"
#include "render/png_writer.h"
#include "team/team_report.h"
#include "team/team_world.h"

namespace uav::cli {

int runTeam(sim::Scenario scenario, const TeamRunRequest& request) {
  team::TeamWorld world(std::move(scenario));
  const InterruptGuard interrupts;
  while (!world.done()) {
    if (interrupts.received()) break;
    world.step();
  }
  io::writeFileAtomically(request.out + "/scenario.json", request.scenarioText);
  team::writeTeamRunOutputs(
      world, request.out,
      {{"scenario_fingerprint", geo::scenarioFingerprint(request.scenarioText)}});
  if (request.figures) {
    // A still like the paper's figures: no HUD.
    figure::FigureOptions still = request.figure;
    still.hud = false;
    render::FigureRenderer renderer(still.widthPx, still.heightPx);
    render::writePng(request.out + "/figure.png", renderer.render(figure::teamScene(world, still)));
  }
  if (!request.quiet) {
    const team::TeamMeasures m = team::measure(world);
    std::cout << world.scenario().name << ": " << toString(world.outcome()) << " after "
              << world.time() << " s (" << world.steps() << " steps), " << m.targetsHit << "/"
              << m.targets << " targets hit by " << world.uavs().size() << " UAVs (" << m.uavsLost
              << " lost), " << world.recording().allocations.size() << " allocations; wrote "
              << request.out
              << "/summary.json, allocations.json, scenario.json, track-ID.csv and plans-ID.json "
                 "per UAV"
              << (request.figures ? ", figure.png" : "") << "\n";
  }
  if (const int signal = interrupts.received()) {
    std::cerr << "uavsim: " << InterruptGuard::name(signal) << ": stopped at t = " << world.time()
              << " s; the outputs in " << request.out << " are whole, up to then\n";
    return 128 + signal;
  }
  return int(world.outcome() == team::TeamOutcome::AllTargetsHit ? kOk : kFailed);
}

}  // namespace uav::cli

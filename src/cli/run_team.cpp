#include "cli/run_team.h"

#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/interrupt.h"
#include "cli/team_export.h"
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
  const figure::RunRenderOptions& ro = request.render;
  const bool drawing = ro.frames || !ro.video.empty();
  std::unique_ptr<figure::RunRenderer> frames;
  figure::RunRenderOptions frameOptions = ro;
  frameOptions.figures = false;  // the team's figure is drawn below
  auto source = [&world] {
    return figure::FrameSource{
        world.time(), world.steps(), world.scenario().name,
        [&world](const figure::FigureOptions& o) { return figure::teamScene(world, o); }};
  };
  if (drawing) {
    frames = std::make_unique<figure::RunRenderer>(
        request.out, frameOptions, world.scenario().sim.timeLimit, world.scenario().sim.dt);
    frames->afterStep(source());
  }
  const InterruptGuard interrupts;
  while (!world.done()) {
    if (interrupts.received()) break;
    world.step();
    if (frames) frames->afterStep(source());
  }
  io::writeFileAtomically(request.out + "/scenario.json", request.scenarioText);
  team::writeTeamRunOutputs(
      world, request.out,
      {{"scenario_fingerprint", geo::scenarioFingerprint(request.scenarioText)}});
  const size_t frameCount = frames ? frames->finishFrames(source()) : 0;
  // Exported from the record as written, as a lone UAV's run is: `uavsim export` of the folder
  // later writes the same bytes.
  std::vector<std::string> exported;
  for (const ExportRequest& e : request.exports)
    for (const std::string& line : exportTeamRun(request.out, e, request.exportOptions))
      exported.push_back(line);
  if (ro.figures) {
    // A still like the paper's figures: no HUD.
    figure::FigureOptions still = ro.figure;
    still.hud = false;
    still.widthPx = ro.width;
    still.heightPx = ro.height;
    render::FigureRenderer renderer(ro.width, ro.height);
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
              << (ro.figures ? ", figure.png" : "");
    if (ro.frames) std::cout << ", " << frameCount << " frames";
    if (!ro.video.empty()) std::cout << ", " << ro.video << " (" << frameCount << " frames)";
    std::cout << "\n";
    for (const std::string& line : exported) std::cout << line << "\n";
  }
  if (const int signal = interrupts.received()) {
    std::cerr << "uavsim: " << InterruptGuard::name(signal) << ": stopped at t = " << world.time()
              << " s; the outputs in " << request.out << " are whole, up to then\n";
    return 128 + signal;
  }
  return int(world.outcome() == team::TeamOutcome::AllTargetsHit ? kOk : kFailed);
}

}  // namespace uav::cli

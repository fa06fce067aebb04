#include "cli/run_team.h"

#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/interrupt.h"
#include "figure/team_scene.h"
#include "geo/export.h"
#include "geo/geo_reference.h"
#include "geo/run_record.h"
#include "io/atomic_file.h"
#include "io/json/json_reader.h"
#include "render/figure_renderer.h"
#include "render/png_writer.h"
#include "team/team_report.h"
#include "team/team_world.h"

namespace uav::cli {
namespace {

/// One UAV of the team as the one-UAV exporters read a run: its scenario (that UAV as `uav`),
/// its plans and its flown track.
geo::RunRecord uavRecord(const team::TeamWorld& world, size_t u, const std::string& dir) {
  geo::RunRecord r;
  r.dir = dir;
  r.scenario = world.scenario();
  r.scenario.uav = world.uavs()[u].spec;
  r.plans = team::uavPlansJson(world, u);
  for (const sim::TrackSample& s : world.uavs()[u].recording.track)
    r.track.push_back({s.time, s.position});
  return r;
}

/// DIR/ID.plan for every UAV; a line for people per UAV.
std::vector<std::string> exportPlans(const team::TeamWorld& world, const std::string& runDir,
                                     const std::string& dir, const ExportOptions& options) {
  const geo::GeoReference reference(*world.scenario().geo);
  geo::QgcOptions qgc = options.qgc;
  qgc.plannedTrack = options.track == "planned";
  io::ensureDirectory(dir);
  std::vector<std::string> lines;
  for (size_t u = 0; u < world.uavs().size(); ++u) {
    if (world.uavs()[u].recording.replans.empty()) continue;  // it never set off: no mission
    size_t waypoints = 0;
    const std::string path = dir + "/" + world.uavs()[u].spec.id + ".plan";
    io::writeFileAtomically(
        path, geo::exportQgcPlan(uavRecord(world, u, runDir), reference, qgc, waypoints));
    lines.push_back(path + ": qgc-plan of " + world.uavs()[u].spec.id + " (" +
                    std::to_string(waypoints) + " waypoints within " +
                    io::json::formatNumber(qgc.toleranceM) + " m of the " + options.track +
                    " track)");
  }
  return lines;
}

}  // namespace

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
  std::vector<std::string> exported;
  for (const std::string& dir : request.planDirs)
    for (const std::string& line : exportPlans(world, request.out, dir, request.exportOptions))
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

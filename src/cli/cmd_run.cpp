// `uavsim run SCENARIO --out DIR`: runs the mission headlessly and writes its record and
// figures (summary.json, track.csv, plans.json, scenario.json, figure.png, leg-N.png; frames and
// video on request).
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "cli/commands.h"
#include "cli/export_options.h"
#include "cli/interrupt.h"
#include "cli/method_option.h"
#include "cli/option_checks.h"
#include "cli/render_options.h"
#include "cli/run_team.h"
#include "figure/run_renderer.h"
#include "geo/run_record.h"
#include "io/atomic_file.h"
#include "io/read_file.h"
#include "io/run_folder.h"
#include "scenario/scenario.h"
#include "sim/world.h"

namespace uav::cli {
namespace {

struct RunOptions {
  std::string scenario;
  std::string out;
  bool quiet = false;
  bool noFigures = false;
  bool noRoadmap = false;
  bool frames = false;
  int frameEvery = 50;
  double frameInterval = 0.0;
  std::string video;
  int fps = 30;
  bool progress = false;
  DrawOptions draw;
  std::string method;
  std::vector<std::string> exports;  ///< FORMAT=FILE
  ExportOptions exportOptions;
  bool force = false;  ///< clear a folder holding another run's files
};

/// "geojson=out/run.geojson" -> {geojson, out/run.geojson}; a bad one is an option error.
ExportRequest parseExport(const std::string& text) {
  const size_t eq = text.find('=');
  ExportRequest r;
  if (eq != std::string::npos) r = {text.substr(0, eq), text.substr(eq + 1)};
  const auto& formats = exportFormats();
  if (eq == std::string::npos || r.out.empty() ||
      std::find(formats.begin(), formats.end(), r.format) == formats.end())
    throw CLI::ValidationError(
        "--export",
        "\"" + text + "\" is not FORMAT=FILE with FORMAT one of geojson, kml, qgc-plan");
  return r;
}

/// A run folder holds one run: another run's files in `dir` are refused, or with --force removed
/// (only the files uavsim writes). Called with the folder's lock held.
void takeOverRunFolder(const std::string& dir, bool force) {
  const std::vector<std::string> old = io::runOutputsIn(dir);
  if (old.empty()) return;
  if (!force) {
    std::string names;
    for (size_t i = 0; i < old.size() && i < 3; ++i) names += (i ? ", " : "") + old[i];
    if (old.size() > 3) names += " and " + std::to_string(old.size() - 3) + " more";
    throw io::OutputError(dir + " holds another run's files (" + names +
                          "): a run folder holds one run; choose another --out, or add --force "
                          "to remove those files first (only files uavsim writes; "
                          "docs/run-output.md)");
  }
  io::removeRunOutputs(dir);
}

}  // namespace

Runner addRunCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "run", "Run a scenario headlessly; write summary.json, track.csv and figures");
  auto opt = std::make_shared<RunOptions>();
  addPathOption(*cmd, "scenario", opt->scenario, "Scenario JSON file")->required();
  addPathOption(*cmd, "--out", opt->out, "Output folder (created if missing)", "a folder")
      ->required();
  cmd->add_flag("--quiet", opt->quiet, "Print nothing on success");
  cmd->add_flag("--no-figures", opt->noFigures,
                "Only summary.json and track.csv: no figure.png, leg-N.png");
  cmd->add_flag("--no-roadmap", opt->noRoadmap,
                "plans.json without final_roadmap (the Voronoi roadmap at the end: 85 MB of JSON "
                "at 100,000 radars)");
  cmd->add_flag("--frames", opt->frames, "Also write DIR/frames/frame-00000.png, ...");
  addNumberOption(*cmd, "--frame-every", opt->frameEvery, NumberRule::wholeFrom(1),
                  "Steps between frames (default 50)");
  addNumberOption(*cmd, "--frame-interval", opt->frameInterval,
                  NumberRule::above(0, "a time in seconds"),
                  "Simulated seconds between frames (replaces --frame-every)");
  addPathOption(*cmd, "--video", opt->video,
                "Stream frames to ffmpeg into FILE (.mp4 H.264 or .gif)");
  addNumberOption(*cmd, "--fps", opt->fps, NumberRule::wholeFrom(1, 240),
                  "Video frames per second (default 30)");
  cmd->add_flag("--progress", opt->progress,
                "Progress line on stderr even when it is not a terminal");
  addDrawOptions(*cmd, opt->draw);
  addMethodOption(*cmd, opt->method);
  cmd->add_option("--export", opt->exports,
                  "FORMAT=FILE (geojson, kml, qgc-plan), repeatable: export the run when it ends "
                  "(the scenario needs geo; a team's qgc-plan=DIR writes DIR/ID.plan per UAV; "
                  "docs/export.md)");
  opt->exportOptions.add(*cmd);
  cmd->add_flag("--force", opt->force,
                "Run into a --out folder that holds another run's files, removing them first "
                "(only the files uavsim writes; docs/run-output.md)");

  return [opt]() {
    // Validate everything before writing anything: a bad scenario or option leaves no folder.
    // Read once: the text run is the text written to scenario.json.
    const std::string scenarioText = sim::readScenarioFile(opt->scenario);
    sim::Scenario scenario = sim::parseScenario(scenarioText, opt->scenario);
    applyMethod(opt->method, scenario);
    std::vector<ExportRequest> exports;
    for (const std::string& e : opt->exports) exports.push_back(parseExport(e));
    if (!exports.empty() && !scenario.geo)
      throw io::InputError({opt->scenario + ": geo: missing: --export needs the scenario's "
                                            "geo origin, \"geo\": {\"origin_deg\": [LAT, LON]} "
                                            "(docs/scenario-format.md)"});
    // A team exports one QGroundControl .plan per UAV: its qgc-plan=DIR writes DIR/ID.plan.
    if (scenario.isTeam)
      for (ExportRequest& e : exports) e.folder = e.format == "qgc-plan";
    checkExportPaths(
        opt->out, exports,
        {{"the --video file", opt->video}, {"the scenario file being run", opt->scenario}},
        "--export");
    figure::RunRenderOptions ro;
    opt->draw.resolve(scenario.render, ro.width, ro.height, ro.figure);
    if (!opt->video.empty()) {
      const std::string ext = opt->video.size() > 4 ? opt->video.substr(opt->video.size() - 4) : "";
      if (ext != ".mp4" && ext != ".gif") {
        std::cerr << "uavsim: --video: \"" << opt->video << "\" must end in .mp4 or .gif\n";
        return int(kBadInput);
      }
    }
    ro.figures = !opt->noFigures;
    ro.frames = opt->frames;
    ro.frameEvery = opt->frameEvery;
    ro.frameInterval = opt->frameInterval;
    ro.video = opt->video;
    ro.fps = opt->fps;
    const bool drawing = ro.frames || !ro.video.empty();
    ro.progress = drawing && (opt->progress || (!opt->quiet && isatty(STDERR_FILENO)));
    if (scenario.isTeam) {
      // A team's run (docs/teams.md): its record, figure, frames and video; exports follow.
      io::ensureDirectory(opt->out);
      const io::RunFolderLock lock(opt->out);
      takeOverRunFolder(opt->out, opt->force);
      return runTeam(std::move(scenario), {opt->scenario, scenarioText, opt->out, opt->quiet, ro,
                                           exports, opt->exportOptions});
    }
    sim::World world(std::move(scenario));

    // One process writes into a folder, and it holds one run (docs/run-output.md).
    io::ensureDirectory(opt->out);
    const io::RunFolderLock lock(opt->out);
    takeOverRunFolder(opt->out, opt->force);

    std::unique_ptr<figure::RunRenderer> renderer;
    if (ro.figures || drawing) {
      renderer = std::make_unique<figure::RunRenderer>(opt->out, ro, world.scenario().sim.timeLimit,
                                                       world.scenario().sim.dt);
      renderer->afterStep(world);
    }
    const InterruptGuard interrupts;
    while (!world.done()) {
      if (const int signal = interrupts.received()) {
        world.interrupt(std::string("interrupted by ") + InterruptGuard::name(signal));
        break;
      }
      world.step();
      if (renderer) renderer->afterStep(world);
    }
    // The record, and beside it the scenario as run: `uavsim export RUNDIR` reads both.
    sim::RunOutputOptions outputs;
    outputs.finalRoadmap = !opt->noRoadmap;
    geo::writeRunRecord(world, opt->out, scenarioText, outputs);
    const size_t frames = renderer ? renderer->finish(world) : 0;
    std::vector<std::string> exported;
    for (const ExportRequest& e : exports)
      exported.push_back(exportRun(opt->out, e, opt->exportOptions));

    if (!opt->quiet) {
      int hits = 0;
      for (const sim::TargetState& t : world.targets()) hits += t.hit ? 1 : 0;
      std::cout << world.scenario().name << ": " << toString(world.outcome()) << " after "
                << world.time() << " s (" << world.steps() << " steps), " << hits << "/"
                << world.targets().size() << " targets hit, " << world.recording().replans.size()
                << " plans; wrote " << opt->out
                << "/summary.json, track.csv, plans.json, scenario.json";
      if (ro.figures)
        std::cout << ", figure.png, " << figure::missionLegs(world).size() << " leg figures";
      if (ro.frames) std::cout << ", " << frames << " frames";
      if (!ro.video.empty()) std::cout << ", " << ro.video << " (" << frames << " frames)";
      std::cout << "\n";
      for (const std::string& line : exported) std::cout << line << "\n";
    }
    if (const int signal = interrupts.received()) {
      std::cerr << "uavsim: " << InterruptGuard::name(signal) << ": stopped at t = " << world.time()
                << " s; the outputs in " << opt->out << " are whole, up to then\n";
      return 128 + signal;
    }
    return int(world.outcome() == sim::Outcome::AllTargetsHit ? kOk : kFailed);
  };
}

}  // namespace uav::cli

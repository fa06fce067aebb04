// `uavsim run SCENARIO --out DIR`: runs the mission headlessly and writes its record and
// figures (summary.json, track.csv, plans.json, figure.png, leg-N.png; frames and video on request).
#include <unistd.h>

#include <iostream>

#include "cli/commands.h"
#include "cli/interrupt.h"
#include "cli/method_option.h"
#include "cli/render_options.h"
#include "figure/run_renderer.h"
#include "sim/scenario.h"
#include "sim/summary.h"
#include "sim/world.h"

namespace uav::cli {
namespace {

struct RunOptions {
  std::string scenario;
  std::string out;
  bool quiet = false;
  bool noFigures = false;
  bool frames = false;
  int frameEvery = 50;
  double frameInterval = 0.0;
  std::string video;
  int fps = 30;
  bool progress = false;
  DrawOptions draw;
  std::string method;
};

}  // namespace

Runner addRunCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "run", "Run a scenario headlessly; write summary.json, track.csv and figures");
  auto opt = std::make_shared<RunOptions>();
  cmd->add_option("scenario", opt->scenario, "Scenario JSON file")->required();
  cmd->add_option("--out", opt->out, "Output folder (created if missing)")->required();
  cmd->add_flag("--quiet", opt->quiet, "Print nothing on success");
  cmd->add_flag("--no-figures", opt->noFigures,
                "Only summary.json and track.csv: no figure.png, leg-N.png");
  cmd->add_flag("--frames", opt->frames, "Also write DIR/frames/frame-00000.png, ...");
  cmd->add_option("--frame-every", opt->frameEvery, "Steps between frames (default 50)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--frame-interval", opt->frameInterval,
                  "Simulated seconds between frames (replaces --frame-every)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--video", opt->video, "Stream frames to ffmpeg into FILE (.mp4 H.264 or .gif)");
  cmd->add_option("--fps", opt->fps, "Video frames per second (default 30)")
      ->check(CLI::Range(1, 240));
  cmd->add_flag("--progress", opt->progress,
                "Progress line on stderr even when it is not a terminal");
  addDrawOptions(*cmd, opt->draw);
  addMethodOption(*cmd, opt->method);

  return [opt]() {
    // Validate everything before writing anything: a bad scenario or option leaves no folder.
    sim::Scenario scenario = sim::loadScenario(opt->scenario);
    applyMethod(opt->method, scenario);
    sim::World world(std::move(scenario));
    figure::RunRenderOptions ro;
    opt->draw.resolve(world.scenario().render, ro.width, ro.height, ro.figure);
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
    sim::writeRunOutputs(world, opt->out);
    const size_t frames = renderer ? renderer->finish(world) : 0;

    if (!opt->quiet) {
      int hits = 0;
      for (const sim::TargetState& t : world.targets()) hits += t.hit ? 1 : 0;
      std::cout << world.scenario().name << ": " << toString(world.outcome()) << " after "
                << world.time() << " s (" << world.steps() << " steps), " << hits << "/"
                << world.targets().size() << " targets hit, " << world.recording().replans.size()
                << " plans; wrote " << opt->out << "/summary.json, track.csv, plans.json";
      if (ro.figures)
        std::cout << ", figure.png, " << figure::missionLegs(world).size() << " leg figures";
      if (ro.frames) std::cout << ", " << frames << " frames";
      if (!ro.video.empty()) std::cout << ", " << ro.video << " (" << frames << " frames)";
      std::cout << "\n";
    }
    if (const int signal = interrupts.received()) {
      std::cerr << "uavsim: " << InterruptGuard::name(signal) << ": stopped at t = "
                << world.time() << " s; the outputs in " << opt->out << " are whole, up to then\n";
      return 128 + signal;
    }
    return int(world.outcome() == sim::Outcome::AllTargetsHit ? kOk : kFailed);
  };
}

}  // namespace uav::cli

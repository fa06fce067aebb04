// `uavsim view SCENARIO`: the mission figure in an X11 window, played live, with a control panel
// (a team's scenario: the team's figure, a row per UAV, follow one, show one).
#include <iostream>
#include <optional>

#include "cli/commands.h"
#include "cli/method_option.h"
#include "cli/option_checks.h"
#include "cli/render_options.h"
#include "scenario/scenario.h"
#include "viewer/viewer_app.h"
#include "viewer/x11_window.h"

namespace uav::cli {
namespace {

/// The index of the team's UAV named `id` (--follow, --only-uav); refused as an OptionError for
/// a lone UAV's scenario or an id the team does not have.
std::optional<size_t> uavIndex(const std::string& option, const std::string& id,
                               const sim::Scenario& scenario) {
  if (id.empty()) return std::nullopt;
  std::string ids;
  for (size_t u = 0; scenario.isTeam && u < scenario.uavs.size(); ++u) {
    if (scenario.uavs[u].id == id) return u;
    ids += (u ? ", " : "") + scenario.uavs[u].id;
  }
  refuseOption(option,
               scenario.isTeam ? "the id of one of the team's UAVs (" + ids + ")"
                               : "used with a team's scenario (this one flies one UAV)",
               id);
}

}  // namespace

Runner addViewCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("view",
                                 "Play the mission live in a window (X11) with a control panel; "
                                 "the figure is the one `render` draws");
  struct Options {
    std::string scenario;
    DrawOptions draw;
    double speed = viewer::kDefaultSpeed;
    bool paused = false;
    double playTo = -1.0;
    std::string screenshot;
    int frames = 0;
    bool noPanel = false;
    bool openPanel = false;
    std::string saveDir = ".";
    double maxFps = 60.0;
    std::string method;
    std::string follow;
    std::string onlyUav;
    double zoom = viewer::kDefaultFollowZoom;
  };
  auto opt = std::make_shared<Options>();
  addPathOption(*cmd, "scenario", opt->scenario, "Scenario JSON file")->required();
  addDrawOptions(*cmd, opt->draw);
  addMethodOption(*cmd, opt->method);
  addNumberOption(*cmd, "--speed", opt->speed,
                  NumberRule::from(viewer::kMinSpeed, viewer::kMaxSpeed,
                                   "a speed in simulated seconds per second"),
                  "Simulated seconds per real second (default 1000)");
  cmd->add_flag("--paused", opt->paused, "Start paused (space plays)");
  addNumberOption(*cmd, "--play-to", opt->playTo, NumberRule::atLeast(0, "a time in seconds"),
                  "Step the simulation to this time, s, before the first frame");
  addPathOption(
      *cmd, "--screenshot", opt->screenshot,
      "Read the window back from the X server after the first frame (or the last of --frames), "
      "write it to this PNG and exit");
  addNumberOption(*cmd, "--frames", opt->frames, NumberRule::wholeFrom(1),
                  "Exit after this many frames");
  cmd->add_flag("--no-panel", opt->noPanel, "No control panel: the window shows the figure alone");
  cmd->add_flag("--open-panel", opt->openPanel,
                "Start with the control panel open (default: collapsed to a small \"Controls\" "
                "tab, top right)");
  addPathOption(*cmd, "--save-dir", opt->saveDir,
                "Folder for PNGs saved with s or the panel (default .)", "a folder");
  addNumberOption(*cmd, "--max-fps", opt->maxFps,
                  NumberRule::from(1, 1000, "a rate in frames per second"),
                  "Upper bound of frames per second (default 60)");
  cmd->add_option("--follow", opt->follow,
                  "A team's scenario: keep the view centred on this UAV (its id)");
  cmd->add_option("--only-uav", opt->onlyUav,
                  "A team's scenario: draw this UAV only (its id), the others left out");
  addNumberOption(*cmd, "--zoom", opt->zoom,
                  NumberRule::from(viewer::kMinFollowZoom, viewer::kMaxFollowZoom, "a zoom factor"),
                  "How far --follow zooms in (default 2: half the battlefield's width)");

  return [opt]() {
    viewer::ViewerLaunch launch;
    launch.scenario = sim::loadScenario(opt->scenario);
    applyMethod(opt->method, launch.scenario);
    opt->draw.resolve(launch.scenario.render, launch.width, launch.height, launch.viewer.figure);
    launch.viewer.speed = opt->speed;
    launch.viewer.playing = !opt->paused;
    launch.viewer.saveDir = opt->saveDir;
    launch.viewer.follow = uavIndex("--follow", opt->follow, launch.scenario);
    launch.viewer.onlyUav = uavIndex("--only-uav", opt->onlyUav, launch.scenario);
    launch.viewer.followZoom = opt->zoom;
    launch.playTo = opt->playTo;
    launch.frames = opt->frames;
    launch.screenshot = opt->screenshot;
    launch.panel = !opt->noPanel;
    launch.panelCollapsed = !opt->openPanel;
    launch.fps = opt->maxFps;
    viewer::ViewerResult result;
    try {
      result = viewer::runViewer(launch);
    } catch (const viewer::NoDisplayError& e) {
      std::cerr << "uavsim view: no X display available (" << e.what()
                << "); run it under a virtual one, e.g. `xvfb-run -a uavsim view ...`, or write "
                   "PNGs with "
                   "`uavsim render`\n";
      return int(kBadInput);
    }
    if (result.screenshot) {
      std::cout << *result.screenshot << ": " << launch.scenario.name << " at t = " << result.time
                << " s, " << result.screenshotWidth << "x" << result.screenshotHeight << " px";
      if (result.panel.visible) {
        std::cout << ", panel at " << result.panel.x << "," << result.panel.y << " size "
                  << result.panel.width << "x" << result.panel.height;
      }
      std::cout << "\n";
    }
    return int(kOk);
  };
}

}  // namespace uav::cli

// `uavsim view SCENARIO`: the mission figure in an X11 window, played live, with a control panel.
#include <iostream>

#include "cli/commands.h"
#include "cli/method_option.h"
#include "cli/render_options.h"
#include "sim/scenario.h"
#include "viewer/viewer_app.h"
#include "viewer/x11_window.h"

namespace uav::cli {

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
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("scenario", opt->scenario, "Scenario JSON file")->required();
  addDrawOptions(*cmd, opt->draw);
  addMethodOption(*cmd, opt->method);
  cmd->add_option("--speed", opt->speed, "Simulated seconds per real second (default 1000)")
      ->check(CLI::Range(viewer::kMinSpeed, viewer::kMaxSpeed));
  cmd->add_flag("--paused", opt->paused, "Start paused (space plays)");
  cmd->add_option("--play-to", opt->playTo,
                  "Step the simulation to this time, s, before the first frame")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option(
      "--screenshot", opt->screenshot,
      "Read the window back from the X server after the first frame (or the last of --frames), "
      "write it to this PNG and exit");
  cmd->add_option("--frames", opt->frames, "Exit after this many frames")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--no-panel", opt->noPanel, "No control panel: the window shows the figure alone");
  cmd->add_flag("--open-panel", opt->openPanel,
                "Start with the control panel open (default: collapsed to a small \"Controls\" "
                "tab, top right)");
  cmd->add_option("--save-dir", opt->saveDir,
                  "Folder for PNGs saved with s or the panel (default .)");
  cmd->add_option("--max-fps", opt->maxFps, "Upper bound of frames per second (default 60)")
      ->check(CLI::Range(1.0, 1000.0));

  return [opt]() {
    viewer::ViewerLaunch launch;
    launch.scenario = sim::loadScenario(opt->scenario);
    applyMethod(opt->method, launch.scenario);
    opt->draw.resolve(launch.scenario.render, launch.width, launch.height, launch.viewer.figure);
    launch.viewer.speed = opt->speed;
    launch.viewer.playing = !opt->paused;
    launch.viewer.saveDir = opt->saveDir;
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

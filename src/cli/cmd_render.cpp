// `uavsim render SCENARIO --at T --out FILE.png`: one frame of the world at time T.
#include <iostream>

#include "cli/commands.h"
#include "cli/method_option.h"
#include "cli/option_checks.h"
#include "cli/render_options.h"
#include "figure/mission_scene.h"
#include "figure/team_scene.h"
#include "io/atomic_file.h"
#include "render/figure_renderer.h"
#include "render/png_writer.h"
#include "scenario/scenario.h"
#include "sim/world.h"
#include "team/team_world.h"

namespace uav::cli {

Runner addRenderCommand(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("render", "Render one frame of the mission at a time T into a PNG");
  struct Options {
    std::string scenario;
    double at = 0.0;
    std::string out;
    DrawOptions draw;
    std::string method;
  };
  auto opt = std::make_shared<Options>();
  addPathOption(*cmd, "scenario", opt->scenario, "Scenario JSON file")->required();
  addNumberOption(*cmd, "--at", opt->at, NumberRule::atLeast(0, "a time in seconds"),
                  "Simulated time, s (the run stops earlier if the mission ends)");
  addPathOption(*cmd, "--out", opt->out, "Output PNG file")->required();
  addDrawOptions(*cmd, opt->draw);
  addMethodOption(*cmd, opt->method);

  return [opt]() {
    int width = 0, height = 0;
    figure::FigureOptions fig;
    sim::Scenario scenario = sim::loadScenario(opt->scenario);
    applyMethod(opt->method, scenario);
    opt->draw.resolve(scenario.render, width, height, fig);
    render::FigureRenderer renderer(width, height);
    // Encoded here and written whole: an output that cannot be written (a full disk) is an
    // io::OutputError naming it, exit 2 (main.cpp).
    std::vector<unsigned char> png;
    std::string name = scenario.name;
    double time = 0.0;
    if (scenario.isTeam) {
      team::TeamWorld world(std::move(scenario));
      while (!world.done() && world.time() < opt->at - 1e-9) world.step();
      png = render::encodePng(renderer.render(figure::teamScene(world, fig)));
      time = world.time();
    } else {
      sim::World world(std::move(scenario));
      while (!world.done() && world.time() < opt->at - 1e-9) world.step();
      png = render::encodePng(renderer.render(figure::missionScene(world, fig)));
      time = world.time();
    }
    if (png.empty()) {
      std::cerr << opt->out << ": PNG encoding failed\n";
      return int(kFailed);
    }
    io::writeFileAtomically(opt->out, png.data(), png.size());
    std::cout << opt->out << ": " << name << " at t = " << time << " s\n";
    return int(kOk);
  };
}

}  // namespace uav::cli

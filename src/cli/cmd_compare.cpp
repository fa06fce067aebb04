// `uavsim compare SCENARIO --out DIR`: one leg planned by several methods, side by side:
// DIR/compare.png (every path over the threat field) and DIR/compare.json (the numbers).
#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "cli/commands.h"
#include "cli/option_checks.h"
#include "cli/render_options.h"
#include "cli/target_option.h"
#include "figure/compare_scene.h"
#include "io/atomic_file.h"
#include "render/figure_renderer.h"
#include "render/png_writer.h"
#include "scenario/scenario.h"
#include "sim/json_report.h"

namespace uav::cli {
namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

/// "paper,refined" -> the methods, in that order, each once; throws CLI::ValidationError naming
/// --methods otherwise.
std::vector<planner::Method> parseMethods(const std::string& list) {
  std::vector<planner::Method> out;
  std::stringstream in(list);
  for (std::string name; std::getline(in, name, ',');) {
    const auto m = planner::parseMethod(name);
    if (!m) {
      throw CLI::ValidationError("--methods", "\"" + name + "\" is not a method (" +
                                                  planner::methodNameList(", ", ", ") + ")");
    }
    if (std::find(out.begin(), out.end(), *m) != out.end())
      throw CLI::ValidationError("--methods", "\"" + name + "\" is listed twice");
    out.push_back(*m);
  }
  if (out.empty()) throw CLI::ValidationError("--methods", "names no method");
  return out;
}

}  // namespace

Runner addCompareCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "compare", "Plan one leg with several methods; write compare.png and compare.json");
  struct Options {
    std::string scenario;
    std::string out;
    std::string methods = planner::methodNameList(",", ",");
    std::string target = "1";
    std::optional<double> k;
    bool noTimings = false;
    DrawOptions draw;
  };
  auto opt = std::make_shared<Options>();
  addPathOption(*cmd, "scenario", opt->scenario, "Scenario JSON file")->required();
  addPathOption(*cmd, "--out", opt->out, "Output folder (created if missing)", "a folder")
      ->required();
  cmd->add_option("--methods", opt->methods,
                  "Comma-separated methods, in legend order (default " +
                      planner::methodNameList(",", ",") + ")");
  addTargetOption(*cmd, opt->target);
  addNumberOption(*cmd, "--k", opt->k, NumberRule::from(0, 1),
                  "Threat/fuel weight k in [0, 1] (default: the scenario's)");
  cmd->add_flag("--no-timings", opt->noTimings,
                "Leave planning times out of the figure (it is then the same on every run)");
  addSizeOption(*cmd, opt->draw, "Image size WxH in pixels (default 1024x1024)");
  cmd->add_option("--hide", opt->draw.hide, "Comma-separated layers to leave out (as for render)");
  cmd->add_option("--title", opt->draw.title, "Figure title");

  return [opt]() {
    // Everything is checked before anything is written.
    sim::Scenario sc = sim::loadScenario(opt->scenario);
    if (opt->k) sc.planner.k = *opt->k;
    const sim::TargetSpec& target = targetOption(sc, opt->target);
    const std::vector<planner::Method> methods = parseMethods(opt->methods);
    for (planner::Method m : methods) sim::checkMethodSettings(m, sc, "--methods");
    figure::FigureOptions fig;
    int width = 0, height = 0;
    opt->draw.resolve(sc.render, width, height, fig);

    auto t0 = std::chrono::steady_clock::now();
    const planner::Planner planner(sc.threats, sc.planner);
    const double roadmapMs = msSince(t0);
    t0 = std::chrono::steady_clock::now();
    planner.corridors();  // built once, outside every method's time
    const double corridorMs = msSince(t0);

    std::vector<figure::ComparedPlan> plans;
    nlohmann::json rows = nlohmann::json::array();
    for (planner::Method m : methods) {
      figure::ComparedPlan c;
      c.plan = planner.plan(m, {sc.uav.start, target.position, sc.uav.headingRad, true});
      c.planningMs = c.plan.planningMs;
      nlohmann::json j = sim::planJson(c.plan, true);
      j["planning_ms"] = c.planningMs;
      rows.push_back(std::move(j));
      plans.push_back(std::move(c));
    }
    std::string best;
    double bestJ = INFINITY;
    for (const figure::ComparedPlan& c : plans) {
      if (c.plan.found() && c.plan.costFine->weighted(c.plan.k) < bestJ) {
        bestJ = c.plan.costFine->weighted(c.plan.k);
        best = std::string(toString(c.plan.method));
      }
    }

    figure::CompareFigureOptions cf;
    cf.hidden = fig.hidden;
    cf.shown = fig.shown;
    cf.timings = !opt->noTimings;
    cf.title = fig.title;
    cf.widthPx = width;
    cf.heightPx = height;
    render::FigureRenderer renderer(width, height);
    const render::Image image = renderer.render(figure::compareScene(
        planner, sc.name, sc.uav.start, target.position, target.id, plans, cf));

    const nlohmann::json summary{
        {"scenario", sc.name},
        {"target", target.id},
        {"k", sc.planner.k},
        {"start_km", sim::pointJson(sc.uav.start)},
        {"goal_km", sim::pointJson(target.position)},
        {"roadmap_ms", roadmapMs},
        {"corridor_graph_ms", corridorMs},
        {"best_method", best.empty() ? nlohmann::json(nullptr) : nlohmann::json(best)},
        {"plans", rows}};
    io::ensureDirectory(opt->out);
    io::writeFileAtomically(opt->out + "/compare.json", summary.dump(2) + "\n");
    render::writePng(opt->out + "/compare.png", image);  // io::OutputError: exit 2

    std::printf("scenario %s: %s from (%.0f, %.0f), k = %.2f\n", sc.name.c_str(), target.id.c_str(),
                sc.uav.start.x(), sc.uav.start.y(), sc.planner.k);
    std::printf("%-8s %-14s %10s %10s %10s %12s\n", "method", "status", "J_fine", "J (own)",
                "length_km", "planning_ms");
    bool all = true;
    for (const figure::ComparedPlan& c : plans) {
      all = all && c.plan.found();
      if (!c.plan.found()) {
        std::printf("%-8s %-14s %s\n", std::string(toString(c.plan.method)).c_str(),
                    std::string(toString(c.plan.status)).c_str(), c.plan.reason.c_str());
        continue;
      }
      std::printf("%-8s %-14s %10.1f %10.1f %10.0f %12.2f\n",
                  std::string(toString(c.plan.method)).c_str(), "found",
                  c.plan.costFine->weighted(c.plan.k), c.plan.total, c.plan.length(), c.planningMs);
    }
    std::printf("wrote %s/compare.png and compare.json (roadmap %.2f ms, corridor graph %.2f ms)\n",
                opt->out.c_str(), roadmapMs, corridorMs);
    return int(all ? kOk : kFailed);
  };
}

}  // namespace uav::cli

// `uavsim sweep SCENARIO`: the plan to one target for k from 0 to 1, as a table or JSON: how the
// decision maker's weight trades fuel against threat (equation 4) on this scenario.
#include <cstdio>
#include <iostream>

#include "cli/commands.h"
#include "cli/method_option.h"
#include "cli/option_checks.h"
#include "cli/target_option.h"
#include "scenario/scenario.h"
#include "sim/json_report.h"

namespace uav::cli {

Runner addSweepCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "sweep", "Plan to one target for k = 0 .. 1 and tabulate length and threat");
  struct Options {
    std::string scenario;
    std::string method;
    std::string target = "1";
    int steps = 11;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  addPathOption(*cmd, "scenario", opt->scenario, "Scenario JSON file")->required();
  addTargetOption(*cmd, opt->target);
  addNumberOption(*cmd, "--steps", opt->steps, NumberRule::wholeFrom(2, 1001),
                  "Values of k, evenly from 0 to 1 (default 11)");
  cmd->add_flag("--json", opt->json, "Print one JSON object instead of a table");
  addMethodOption(*cmd, opt->method);

  return [opt]() {
    sim::Scenario sc = sim::loadScenario(opt->scenario);
    applyMethod(opt->method, sc);
    const sim::TargetSpec& target = targetOption(sc, opt->target);
    planner::Planner planner(sc.threats, sc.planner);  // one roadmap; k only reweights it
    nlohmann::json rows = nlohmann::json::array();
    if (!opt->json) {
      std::printf("scenario %s: %s plans from (%.0f, %.0f) to %s for k = 0 .. 1\n", sc.name.c_str(),
                  std::string(toString(sc.planner.method)).c_str(), sc.uav.start.x(),
                  sc.uav.start.y(), target.id.c_str());
      std::printf("%6s %12s %12s %12s %12s %12s %12s %12s\n", "k", "length_km", "on_graph_km",
                  "radar", "sam", "threat", "J", "J_fine");
    }
    bool allFound = true;
    for (int i = 0; i < opt->steps; ++i) {
      const double k = static_cast<double>(i) / (opt->steps - 1);
      planner.setWeight(k);
      const planner::Plan plan =
          planner.plan({sc.uav.start, target.position, sc.uav.headingRad, /*yardstick=*/true});
      allFound = allFound && plan.found();
      if (opt->json) {
        rows.push_back(sim::planJson(plan, false));
      } else if (plan.found()) {
        double onGraph = 0.0;  // along Voronoi edges, the rest being APF connectors
        for (const planner::PlanPart& part : plan.parts)
          if (part.kind == planner::PlanPart::Kind::Route) onGraph += part.cost.fuel;
        std::printf("%6.2f %12.1f %12.1f %12.2f %12.2f %12.2f %12.2f %12.2f\n", k, plan.length(),
                    onGraph, plan.cost.radar, plan.cost.sam, plan.cost.threat(), plan.total,
                    plan.costFine->weighted(k));
      } else {
        std::printf("%6.2f %s: %s\n", k, std::string(toString(plan.status)).c_str(),
                    plan.reason.c_str());
      }
    }
    if (opt->json) {
      std::cout << nlohmann::json{{"scenario", sc.name},
                                  {"method", std::string(toString(sc.planner.method))},
                                  {"target", target.id},
                                  {"plans", rows}}
                       .dump(2)
                << "\n";
    }
    return int(allFound ? kOk : kFailed);
  };
}

}  // namespace uav::cli

// `uavsim plan SCENARIO`: one plan from the UAV's start to a target, printed or as JSON.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string_view>

#include "cli/commands.h"
#include "cli/method_option.h"
#include "cli/option_checks.h"
#include "cli/target_option.h"
#include "scenario/scenario.h"
#include "sim/json_report.h"
#include "sim/json_stream.h"

namespace uav::cli {
namespace {

struct PlanOptions {
  std::string scenario;
  std::string method;
  std::optional<double> k;
  std::string target = "1";
  bool json = false;
  bool roadmap = false;  ///< with --json: the whole Voronoi roadmap too
  std::string edgeCosts = "when-reached";
};

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void printHuman(const sim::Scenario& sc, const sim::TargetSpec& target,
                const planner::Planner& planner, const planner::Plan& plan, double roadmapMs,
                double planMs) {
  auto where = [](bool inside) {
    return inside ? "inside the threat region" : "outside the threat region";
  };
  std::printf("scenario %s: %s plan to %s, k = %.2f: %s\n", sc.name.c_str(),
              std::string(toString(plan.method)).c_str(), target.id.c_str(), plan.k,
              std::string(toString(plan.status)).c_str());
  std::printf("  start (%.1f, %.1f) km, %s\n", sc.uav.start.x(), sc.uav.start.y(),
              where(plan.startInsideThreatRegion));
  std::printf("  goal  (%.1f, %.1f) km, %s\n", target.position.x(), target.position.y(),
              where(plan.goalInsideThreatRegion));
  std::printf("  roadmap: %zu vertices, %zu edges\n", planner.roadmap().nodes.size(),
              planner.roadmap().edges.size());
  if (!plan.found()) {
    std::printf("  no plan: %s\n", plan.reason.c_str());
    return;
  }
  for (const planner::PlanPart& part : plan.parts) {
    std::printf("  %-16s %8.1f km  radar %10.3f  sam %10.3f\n",
                std::string(toString(part.kind)).c_str(), part.cost.fuel, part.cost.radar,
                part.cost.sam);
  }
  std::printf("  cost: fuel %.1f km, radar %.3f, sam %.3f, total J %.3f\n", plan.cost.fuel,
              plan.cost.radar, plan.cost.sam, plan.total);
  if (plan.costFine) {
    std::printf("  cost_fine (pieces of at most 1 km): radar %.3f, sam %.3f, J_fine %.3f\n",
                plan.costFine->radar, plan.costFine->sam, plan.costFine->weighted(plan.k));
  }
  if (!plan.fallback.empty()) {
    std::printf("  made by the %s fallback (%s)\n", plan.fallback.c_str(), plan.reason.c_str());
  }
  std::printf("  %zu route edges, %zu path points, closest kill zone %.1f km away\n",
              plan.routeEdges.size(), plan.path.size(), plan.minRadarMargin);
  std::printf("  roadmap %.2f ms, planning %.2f ms (%zu of the roadmap's edges costed)\n",
              roadmapMs, planMs, planner.costedEdgeCount());
}

/// The plan's JSON with "voronoi" (the last key in sorted order) added, written as it is made:
/// the roadmap of a large field is never held as one document.
void printWithRoadmap(const nlohmann::json& planJson, const planner::Planner& planner) {
  sim::JsonStreamWriter out([](std::string_view piece) { std::cout << piece; }, 2);
  out.beginObject();
  out.members(planJson);
  out.key("voronoi");
  sim::writeRoadmapJson(out, planner);
  out.end();
  std::cout << "\n";
}

}  // namespace

Runner addPlanCommand(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("plan", "Plan from the UAV's start to one target and print the plan");
  auto opt = std::make_shared<PlanOptions>();
  addPathOption(*cmd, "scenario", opt->scenario, "Scenario JSON file")->required();
  addNumberOption(*cmd, "--k", opt->k, NumberRule::from(0, 1),
                  "Threat/fuel weight k in [0, 1] (default: the scenario's)");
  addTargetOption(*cmd, opt->target);
  auto* json = cmd->add_flag("--json", opt->json, "Print one JSON object instead of text");
  cmd->add_flag("--roadmap", opt->roadmap,
                "With --json: add the whole Voronoi roadmap (\"voronoi\": vertices, edges with "
                "their costs; 156 MB at 100,000 radars)")
      ->needs(json);
  addMethodOption(*cmd, opt->method);
  cmd->add_option("--edge-costs", opt->edgeCosts,
                  "When the roadmap's edges are costed at scale: when-reached (as the plan's "
                  "search reaches them; one plan needs a part of them) or at-build (all, on every "
                  "core, before planning). The plan is the same either way (default: "
                  "when-reached)")
      ->check(CLI::IsMember({"when-reached", "at-build"}));

  return [opt]() {
    sim::Scenario sc = sim::loadScenario(opt->scenario);
    if (opt->k) sc.planner.k = *opt->k;
    applyMethod(opt->method, sc);
    const sim::TargetSpec& target = targetOption(sc, opt->target);
    sc.planner.edgeCosting = opt->edgeCosts == "at-build" ? planner::EdgeCosting::AtBuild
                                                          : planner::EdgeCosting::WhenReached;

    auto t0 = std::chrono::steady_clock::now();
    const planner::Planner planner(sc.threats, sc.planner);
    const double roadmapMs = msSince(t0);
    const planner::Plan plan =
        planner.plan({sc.uav.start, target.position, sc.uav.headingRad, /*yardstick=*/true});
    const double planMs = plan.planningMs;  // the yardstick not timed

    if (opt->json) {
      nlohmann::json j = sim::planJson(plan, true);
      j["scenario"] = sc.name;
      j["target"] = target.id;
      j["start_km"] = sim::pointJson(sc.uav.start);
      j["goal_km"] = sim::pointJson(target.position);
      j["roadmap_ms"] = roadmapMs;
      j["planning_ms"] = planMs;
      j["roadmap_edges_costed"] = planner.costedEdgeCount();
      if (opt->roadmap) {
        printWithRoadmap(j, planner);
      } else {
        std::cout << j.dump(2) << "\n";
      }
    } else {
      printHuman(sc, target, planner, plan, roadmapMs, planMs);
    }
    return int(plan.found() ? kOk : kFailed);
  };
}

}  // namespace uav::cli

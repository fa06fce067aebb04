// `uavsim allocate SCENARIO --uav X,Y[,SPEED]...`: which UAV of a team attacks which of the
// scenario's targets, in which order (docs/teams.md), on costs from the planner.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/commands.h"
#include "cli/option_checks.h"
#include "planner/planner.h"
#include "scenario/scenario.h"
#include "sim/json_report.h"
#include "team/allocation.h"
#include "team/team_costs.h"

namespace uav::cli {
namespace {

struct AllocateOptions {
  std::string scenario;
  std::vector<std::string> uavs;
  std::string objective = "total_cost";
  std::string method = "auto";
  bool json = false;
};

/// "X,Y" or "X,Y,SPEED" (km, km, km/s); the speed defaults to the scenario's UAV's.
team::TeamMember parseUav(const std::string& text, double defaultSpeed) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string p; std::getline(in, p, ',');) parts.push_back(p);
  if (parts.size() != 2 && parts.size() != 3)
    refuseOption("--uav", "X,Y or X,Y,SPEED (km, km, km/s)", text);
  team::TeamMember m;
  m.start = {parseNumber("--uav", parts[0], NumberRule::from(-1e6, 1e6, "a position in km")),
             parseNumber("--uav", parts[1], NumberRule::from(-1e6, 1e6, "a position in km"))};
  m.speedKmPerS = parts.size() == 3
                      ? parseNumber("--uav", parts[2], NumberRule::above(0, "a speed in km/s"))
                      : defaultSpeed;
  return m;
}

}  // namespace

Runner addAllocateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "allocate", "Give the scenario's targets to a team of UAVs, each its targets in order");
  auto opt = std::make_shared<AllocateOptions>();
  addPathOption(*cmd, "scenario", opt->scenario, "Scenario JSON file")->required();
  cmd->add_option("--uav", opt->uavs,
                  "Another UAV of the team, X,Y or X,Y,SPEED (km, km, km/s; the speed defaults "
                  "to the scenario's UAV's); the scenario's UAV (a team's UAVs) come first");
  cmd->add_option("--objective", opt->objective,
                  "total_cost (the sum of J, default) or makespan (the time of the last hit)")
      ->check(CLI::IsMember({"total_cost", "makespan"}));
  cmd->add_option("--method", opt->method,
                  "exact (dynamic programming, at most 12 targets), fast (insertion and local "
                  "search) or auto (default: exact up to 10 targets)")
      ->check(CLI::IsMember({"auto", "exact", "fast"}));
  cmd->add_flag("--json", opt->json, "Print one JSON object instead of text");

  return [opt]() {
    const sim::Scenario sc = sim::loadScenario(opt->scenario);
    // The scenario's UAVs (a team's by their ids), then one per --uav.
    std::vector<team::TeamMember> members;
    std::vector<std::string> names;
    for (const sim::UavSpec& u : sc.uavs) {
      members.push_back({u.start, u.speed});
      names.push_back(sc.isTeam ? u.id : "U" + std::to_string(names.size() + 1));
    }
    for (const std::string& u : opt->uavs) {
      members.push_back(parseUav(u, sc.uav.speed));
      names.push_back("U" + std::to_string(names.size() + 1));
      if (!sc.threats.battlefield.contains(members.back().start))
        refuseOption("--uav", "a start inside the battlefield", u);
    }
    if (opt->method == "exact" && sc.targets.size() > team::kExactMaxTargets)
      throw OptionError("--method exact takes at most " + std::to_string(team::kExactMaxTargets) +
                        " targets; " + opt->scenario + " has " + std::to_string(sc.targets.size()));
    const team::Objective objective =
        opt->objective == "makespan" ? team::Objective::Makespan : team::Objective::TotalCost;
    const planner::Planner planner(sc.threats, sc.planner);
    std::vector<planner::Vec2> goals;
    for (const sim::TargetSpec& t : sc.targets) goals.push_back(t.position);
    const team::LegCosts costs = team::teamLegCosts(planner, members, goals, objective);
    const team::Allocation a = opt->method == "exact"  ? team::allocateExact(costs, objective)
                               : opt->method == "fast" ? team::allocateFast(costs, objective)
                                                       : team::allocate(costs, objective);
    auto reachesNone = [&](size_t u) {  // a start in a kill zone, or walled in
      for (size_t t = 0; t < goals.size(); ++t)
        if (std::isfinite(costs.leg(u, team::LegCosts::kStart, t))) return false;
      return true;
    };

    if (opt->json) {
      nlohmann::json uavs = nlohmann::json::array();
      for (size_t u = 0; u < members.size(); ++u) {
        nlohmann::json targets = nlohmann::json::array();
        for (size_t t : a.routes[u]) targets.push_back(sc.targets[t].id);
        uavs.push_back({{"id", names[u]},
                        {"start_km", sim::pointJson(members[u].start)},
                        {"speed_km_s", members[u].speedKmPerS},
                        {"targets", targets},
                        {"reaches_no_target", reachesNone(u)},
                        {"value", team::routeCost(costs, u, a.routes[u])}});
      }
      nlohmann::json unassigned = nlohmann::json::array();
      for (size_t t : a.unassigned) unassigned.push_back(sc.targets[t].id);
      const nlohmann::json out{{"scenario", sc.name},   {"objective", opt->objective},
                               {"method", opt->method}, {"value", a.value},
                               {"uavs", uavs},          {"unassigned", unassigned}};
      std::cout << out.dump(2) << "\n";
    } else {
      std::printf("scenario %s: %zu target%s, %zu UAV%s, %s (%s): %.1f%s\n", sc.name.c_str(),
                  sc.targets.size(), sc.targets.size() == 1 ? "" : "s", members.size(),
                  members.size() == 1 ? "" : "s", opt->objective.c_str(), opt->method.c_str(),
                  a.value, objective == team::Objective::Makespan ? " s" : "");
      for (size_t u = 0; u < members.size(); ++u) {
        std::string list;
        for (size_t t : a.routes[u]) list += (list.empty() ? "" : ", ") + sc.targets[t].id;
        if (list.empty()) list = reachesNone(u) ? "none (it can reach no target)" : "none";
        std::printf("  %s from (%.1f, %.1f) km at %.3f km/s: %s\n", names[u].c_str(),
                    members[u].start.x(), members[u].start.y(), members[u].speedKmPerS,
                    list.c_str());
      }
      if (!a.unassigned.empty()) {
        std::string list;
        for (size_t t : a.unassigned) list += (list.empty() ? "" : ", ") + sc.targets[t].id;
        std::printf("  no UAV can reach: %s\n", list.c_str());
      }
    }
    return a.unassigned.empty() ? int(kOk) : int(kFailed);
  };
}

}  // namespace uav::cli

#pragma once
/// The machine-readable record of a run: summary.json and track.csv (docs/run-output.md).
#include <nlohmann/json.hpp>
#include <string>

#include "sim/world.h"

namespace uav::sim {

/// summary.json of a finished (or stopped) world. Measured wall times live only in fields whose
/// names end in "_ms", so masking those makes two runs of a scenario byte-identical.
nlohmann::json summaryJson(const World& world);

/// track.csv: one row per step: time_s, x_km, y_km, heading_deg, target, plan_id.
std::string trackCsv(const World& world);

/// plans.json: every planner call with its whole plan (parts, costs, path in km) and the
/// Voronoi roadmap in force at the end, for analysis and plotting outside uavsim.
nlohmann::json plansJson(const World& world);

/// Writes summary.json, track.csv and plans.json into dir (created when missing), each file whole.
void writeRunOutputs(const World& world, const std::string& dir);

}  // namespace uav::sim

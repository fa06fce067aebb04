#pragma once
/// The machine-readable record of a run: summary.json, track.csv and plans.json
/// (docs/run-output.md).
#include <nlohmann/json.hpp>
#include <string>

#include "sim/world.h"

namespace uav::sim {

/// summary.json of a finished (or stopped) world. Measured wall times live only in fields whose
/// names end in "_ms", so masking those makes two runs of a scenario byte-identical.
nlohmann::json summaryJson(const World& world);

/// track.csv: one row per step: time_s, x_km, y_km, heading_deg, target, plan_id.
std::string trackCsv(const World& world);
/// The same of any UAV's track (a team's), its targets named from `targets`.
std::string trackCsv(const std::vector<TrackSample>& track, const std::vector<TargetSpec>& targets);

/// One entry of plans.json's plans[]: the plan with its path, and which call it was (id,
/// time_s, reason, target named from `targets`, kind).
nlohmann::json replanPlanJson(const Replan& replan, const std::vector<TargetSpec>& targets);

/// plans.json: every planner call with its whole plan (parts, costs, path in km) and, when
/// withFinalRoadmap, the Voronoi roadmap in force at the end, for analysis and plotting outside
/// uavsim. The document whole, for small runs and tests: writePlansJson writes its bytes without
/// holding it.
nlohmann::json plansJson(const World& world, bool withFinalRoadmap = true);

/// Writes plansJson(world, withFinalRoadmap).dump() and a newline to `path`, byte for byte,
/// plan by plan and edge by edge into one atomic file (io::AtomicFileWriter: whole or not at
/// all), so that its memory is that of the largest plan, not of the file. Throws
/// io::OutputError naming the path.
void writePlansJson(const World& world, const std::string& path, bool withFinalRoadmap = true);

/// What writeRunOutputs leaves out.
struct RunOutputOptions {
  bool finalRoadmap = true;  ///< plans.json's final_roadmap (`uavsim run --no-roadmap` clears it)
};

/// Writes summary.json, track.csv and plans.json into dir (created when missing), each file whole.
void writeRunOutputs(const World& world, const std::string& dir,
                     const RunOutputOptions& options = {});

}  // namespace uav::sim

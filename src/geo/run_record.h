#pragma once
/// A finished run as `uavsim run` left it in its folder: the scenario it ran (scenario.json),
/// summary.json, track.csv and plans.json, read back for export (docs/export.md).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/scenario.h"

namespace uav::geo {

struct TrackPoint {
  double time = 0.0;  ///< s
  planner::Vec2 km{0.0, 0.0};
};

struct RunRecord {
  std::string dir;
  sim::Scenario scenario;
  nlohmann::json summary;
  nlohmann::json plans;  ///< plans.json: {"plans": [...]}, each with "path"
  std::vector<TrackPoint> track;
};

/// Reads RUNDIR. Throws sim::ScenarioError naming the file and what is wrong (a missing file, a
/// row of track.csv that is not numbers, a scenario with problems): bad input, exit 2.
RunRecord loadRunRecord(const std::string& dir);

}  // namespace uav::geo

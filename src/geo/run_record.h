#pragma once
/// A finished run as `uavsim run` leaves it in its folder: the scenario it ran (scenario.json),
/// summary.json, track.csv and plans.json; written once, and read back for export after checking
/// that the files are one run's and hold what export needs (docs/export.md).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "sim/summary.h"
#include "sim/world.h"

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

/// The fingerprint of a scenario file's bytes, as summary.json's `scenario_fingerprint` records
/// it: FNV-1a (64 bits) in 16 lowercase hex digits.
std::string scenarioFingerprint(const std::string& scenarioText);

/// Writes the record of a finished (or stopped) world into `dir` (created when missing), each
/// file whole: scenario.json (`scenarioText`, the bytes the world was loaded from), track.csv,
/// plans.json, and last summary.json with the `scenario_fingerprint` of scenario.json. Throws
/// io::OutputError naming a file that cannot be written.
void writeRunRecord(const sim::World& world, const std::string& dir,
                    const std::string& scenarioText, const sim::RunOutputOptions& options = {});

/// Reads RUNDIR and checks that its files are one run's: scenario.json is the scenario whose
/// fingerprint summary.json records, track.csv has the header, one row per step of
/// summary.json's `steps` and finite numbers, plans.json has one plan per replan of the summary
/// with finite points, and every field export reads has its type. Throws io::InputError
/// (bad input, exit 2) naming the file and the line (track.csv) or field (JSON) that is wrong.
RunRecord loadRunRecord(const std::string& dir);

}  // namespace uav::geo

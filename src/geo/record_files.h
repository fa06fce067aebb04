#pragma once
/// The files of a run folder read and checked the same way for a lone UAV's run (run_record) and
/// a team's (team_record): the JSON files, the scenario against summary.json's fingerprint,
/// plans.json-shaped files and track.csv-shaped files. Internal to those two.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "geo/record_fields.h"
#include "geo/run_record.h"
#include "scenario/scenario.h"

namespace uav::geo {

/// The bytes of a file of the run folder; a file that cannot be read throws io::InputError
/// "PATH: cannot read the file: REASON (is this the --out folder of uavsim run?)".
std::string readRecordFile(const std::string& path);

/// A JSON object of the run folder; anything else throws io::InputError "PATH: not a JSON
/// object".
nlohmann::json readRecordJson(const std::string& path);

/// DIR/scenario.json, checked to be the scenario whose fingerprint `summary` (already checked to
/// have a string scenario_fingerprint) records, and parsed.
sim::Scenario recordedScenario(const std::string& dir, const nlohmann::json& summary);

/// summary.json's target_moves[]: each with its target, time and destination.
void checkTargetMoves(const nlohmann::json& summary, const RecordFields& f);

/// A plans.json (a lone UAV's, or a team UAV's plans-ID.json): one plan per replan the summary
/// records, each with the fields export reads and finite points.
void checkPlans(const nlohmann::json& plans, size_t replans, const RecordFields& f);

/// A track.csv (a lone UAV's, or a team UAV's track-ID.csv): its header, then rows of 6 fields,
/// time and position finite numbers, the plan id a whole number.
struct TrackRows {
  std::vector<TrackPoint> points;
  size_t lastLine = 1;  ///< the line number of the last row (1: the header alone)
};
TrackRows readTrackRows(const std::string& path);

}  // namespace uav::geo

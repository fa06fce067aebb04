#pragma once
/// A team's run folder read back for export (docs/export.md, "A team"): summary.json with its
/// team section and one per UAV, scenario.json, and per UAV track-ID.csv and plans-ID.json,
/// checked as a lone UAV's record is before anything is written.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "geo/run_record.h"
#include "scenario/scenario.h"

namespace uav::geo {

/// One UAV of the team.
struct TeamUavRecord {
  std::string id;
  std::string status;  ///< summary.json's uavs[].status: flying, done, destroyed, ...
  /// The UAV as the one-UAV exporters read a run, so that they draw it unchanged: the team's
  /// scenario with this UAV as `uav`; its plans-ID.json and track-ID.csv; and a summary in the
  /// lone run's shape holding what they read of it (`scenario`, `method`, `outcome` and
  /// `sim_time_s` of the team's run, `track` with this UAV's `length_km` and `threat_cost`, and
  /// `targets` with one entry per strike of this UAV, `hit` true, its time and position).
  RunRecord run;
};

struct TeamRecord {
  std::string dir;
  sim::Scenario scenario;
  nlohmann::json summary;
  std::vector<TeamUavRecord> uavs;  ///< in the scenario's order
};

/// Whether DIR holds a team's run: its summary.json reads as a JSON object with a `team`
/// section. False when summary.json cannot be read (loadRunRecord then says why).
bool isTeamRunFolder(const std::string& dir);

/// Reads a team's RUNDIR and checks it: scenario.json is the team's scenario whose fingerprint
/// summary.json records, summary.json has every field export reads with its type (one section
/// per UAV of the scenario), each UAV's plans-ID.json has one plan per replan of its section,
/// each track-ID.csv has the header, finite numbers and at most one row per step of the run,
/// none after its end. Throws io::InputError (exit 2) naming the file and the line or field.
TeamRecord loadTeamRecord(const std::string& dir);

}  // namespace uav::geo

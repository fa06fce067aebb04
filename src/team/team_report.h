#pragma once
/// The record of a team's run (docs/run-output.md, "A team's run"): summary.json with a team
/// section and one per UAV, allocations.json (every re-decision with its cause, cost matrix and
/// routes), and per UAV track-ID.csv and plans-ID.json.
#include <nlohmann/json.hpp>
#include <string>

#include "team/team_world.h"

namespace uav::team {

/// The team's measures, for summary.json and campaign reports.
struct TeamMeasures {
  int targetsHit = 0;
  int targets = 0;
  double makespanS = 0.0;  ///< the time of the last hit (0 when none)
  double totalCost = 0.0;  ///< J of the flown tracks, summed over the UAVs
  double minSeparationKm = INFINITY;
  int separationConflicts = 0;   ///< spans below min_separation_km on the flown tracks
  double arrivalSpreadS = 0.0;   ///< the largest spread of a simultaneous attack
  int attacksOutsideWindow = 0;  ///< simultaneous attacks whose spread exceeded their window
  int uavsLost = 0;              ///< lost, destroyed or stuck
  SeparationReport separation;   ///< of the flown tracks (TeamWorld::separation)
};
TeamMeasures measure(const TeamWorld& world);

nlohmann::json teamSummaryJson(const TeamWorld& world);
nlohmann::json allocationsJson(const TeamWorld& world);
/// track.csv's columns for UAV u.
std::string uavTrackCsv(const TeamWorld& world, size_t u);
nlohmann::json uavPlansJson(const TeamWorld& world, size_t u);

/// Writes track-ID.csv, plans-ID.json, allocations.json and last summary.json (with the
/// members of `summaryExtras` added, e.g. the scenario's fingerprint) into dir, each whole.
void writeTeamRunOutputs(const TeamWorld& world, const std::string& dir,
                         const nlohmann::json& summaryExtras = nlohmann::json::object());

}  // namespace uav::team

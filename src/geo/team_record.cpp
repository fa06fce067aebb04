#include "geo/team_record.h"

#include <cmath>

#include "geo/record_files.h"
#include "io/errors.h"
#include "io/json/json_reader.h"
#include "io/read_file.h"

namespace uav::geo {

using nlohmann::json;

namespace {

// The team summary's fields that export reads or checks the UAVs' files against.
void checkTeamSummary(const json& s, const RecordFields& f) {
  for (const char* key : {"scenario", "scenario_fingerprint", "method", "outcome"})
    f.string(s, key, "");
  f.number(s, "sim_time_s", "");
  f.count(s, "steps", "");
  f.object(s, "team", "");
  const json& uavs = f.array(s, "uavs", "");
  for (size_t i = 0; i < uavs.size(); ++i) {
    const std::string at = "uavs[" + std::to_string(i) + "]";
    const json& u = f.objectAt(uavs, i, "uavs");
    f.string(u, "id", at);
    f.string(u, "status", at);
    f.array(u, "replans", at);
    const json& hits = f.array(u, "hits", at);
    for (size_t j = 0; j < hits.size(); ++j) {
      const std::string hitAt = at + ".hits[" + std::to_string(j) + "]";
      const json& h = f.objectAt(hits, j, at + ".hits");
      f.string(h, "target", hitAt);
      f.number(h, "time_s", hitAt);
      f.point(f.need(h, "position_km", hitAt), hitAt + ".position_km");
    }
    const json& track = f.object(u, "track", at);
    f.number(track, "length_km", at + ".track");
    const json& fine = f.object(track, "cost_fine", at + ".track");
    f.number(fine, "radar", at + ".track.cost_fine");
    f.number(fine, "sam", at + ".track.cost_fine");
  }
  checkTargetMoves(s, f);
}

// The UAV's section in the lone run's shape, holding what the one-UAV exporters read of it.
json loneShapedSummary(const json& team, const json& uav) {
  json targets = json::array();
  for (const json& h : uav["hits"])
    targets.push_back({{"id", h["target"]},
                       {"hit", true},
                       {"hit_time_s", h["time_s"]},
                       {"hit_position_km", h["position_km"]}});
  const json& fine = uav["track"]["cost_fine"];
  // As a lone UAV's summary has it: the radar and SAM parts of the flown track's cost.
  const double threatCost = fine["radar"].get<double>() + fine["sam"].get<double>();
  return {{"scenario", team["scenario"]},
          {"method", team["method"]},
          {"outcome", team["outcome"]},
          {"sim_time_s", team["sim_time_s"]},
          {"track", {{"length_km", uav["track"]["length_km"]}, {"threat_cost", threatCost}}},
          {"targets", targets}};
}

// track-ID.csv: a UAV records a row per step while it is in the air, so at most the run's steps,
// none after the run's end.
std::vector<TrackPoint> readUavTrack(const std::string& path, const json& summary) {
  TrackRows rows = readTrackRows(path);
  const size_t steps = summary["steps"].get<size_t>();
  if (rows.points.size() > steps)
    throw io::InputError({path + ": " + std::to_string(rows.points.size()) +
                          " rows, but summary.json records " + std::to_string(steps) +
                          " steps, at most one row each (the track of another run?)"});
  // Rows carry the time to the millisecond.
  const double end = summary["sim_time_s"].get<double>();
  if (!rows.points.empty() && rows.points.back().time > end + 0.0005 + 1e-9 * std::abs(end))
    throw io::InputError({path + ":" + std::to_string(rows.lastLine) + ": time_s " +
                          io::json::formatNumber(rows.points.back().time) +
                          " is after the end of the run, summary.json's sim_time_s " +
                          io::json::formatNumber(end)});
  return std::move(rows.points);
}

}  // namespace

bool isTeamRunFolder(const std::string& dir) {
  const std::optional<std::string> text = io::readFileIfPresent(dir + "/summary.json");
  if (!text) return false;
  const json j = json::parse(*text, nullptr, false);
  return !j.is_discarded() && j.is_object() && j.contains("team");
}

TeamRecord loadTeamRecord(const std::string& dir) {
  TeamRecord r;
  r.dir = dir;
  const std::string summaryPath = dir + "/summary.json";
  const RecordFields fields(summaryPath);
  r.summary = readRecordJson(summaryPath);
  checkTeamSummary(r.summary, fields);
  r.scenario = recordedScenario(dir, r.summary);

  // The fingerprint ties scenario.json to the summary; the UAVs must still be the scenario's,
  // in its order, for each to be drawn with its own start.
  const json& sections = r.summary["uavs"];
  std::string recorded, scenarioIds;
  for (const json& u : sections)
    recorded += (recorded.empty() ? "" : ", ") + u["id"].get<std::string>();
  for (const sim::UavSpec& u : r.scenario.uavs)
    scenarioIds += (scenarioIds.empty() ? "" : ", ") + u.id;
  if (!r.scenario.isTeam || recorded != scenarioIds)
    fields.fail("uavs", "[" + recorded + "], but " + dir + "/scenario.json flies [" + scenarioIds +
                            "] (the summary of another run?)");

  for (size_t i = 0; i < sections.size(); ++i) {
    const json& section = sections[i];
    TeamUavRecord u;
    u.id = section["id"].get<std::string>();
    u.status = section["status"].get<std::string>();
    u.run.dir = dir;
    u.run.scenario = r.scenario;
    u.run.scenario.uav = r.scenario.uavs[i];
    u.run.summary = loneShapedSummary(r.summary, section);

    const std::string plansPath = dir + "/plans-" + u.id + ".json";
    const RecordFields planFields(plansPath);
    u.run.plans = readRecordJson(plansPath);
    checkPlans(u.run.plans, section["replans"].size(), planFields);
    if (planFields.string(u.run.plans, "uav", "") != u.id)
      planFields.fail("uav", "\"" + u.run.plans["uav"].get<std::string>() + "\", but the file is " +
                                 u.id + "'s (the plans of another UAV?)");
    u.run.track = readUavTrack(dir + "/track-" + u.id + ".csv", r.summary);
    r.uavs.push_back(std::move(u));
  }
  return r;
}

}  // namespace uav::geo

#include "geo/run_record.h"

#include <cinttypes>
#include <cmath>
#include <cstdio>

#include "geo/record_files.h"
#include "io/atomic_file.h"
#include "io/json/json_reader.h"
#include "sim/summary.h"

namespace uav::geo {

using nlohmann::json;

namespace {

// The summary's fields that export reads or checks the other files against.
void checkSummary(const json& s, const RecordFields& f) {
  for (const char* key : {"scenario", "scenario_fingerprint", "method", "outcome"})
    f.string(s, key, "");
  f.number(s, "sim_time_s", "");
  f.count(s, "steps", "");
  f.array(s, "replans", "");
  const json& track = f.object(s, "track", "");
  f.number(track, "length_km", "track");
  f.number(track, "threat_cost", "track");
  const json& targets = f.array(s, "targets", "");
  for (size_t i = 0; i < targets.size(); ++i) {
    const std::string at = "targets[" + std::to_string(i) + "]";
    const json& t = f.objectAt(targets, i, "targets");
    f.string(t, "id", at);
    if (!f.boolean(t, "hit", at)) continue;
    f.number(t, "hit_time_s", at);
    f.point(f.need(t, "hit_position_km", at), at + ".hit_position_km");
  }
  checkTargetMoves(s, f);
}

// track.csv: as many rows as the summary's steps, the last at its sim_time_s.
std::vector<TrackPoint> readTrack(const std::string& path, const json& summary) {
  TrackRows rows = readTrackRows(path);
  const std::vector<TrackPoint>& track = rows.points;
  const size_t steps = summary["steps"].get<size_t>();
  if (track.size() != steps)
    throw io::InputError({path + ": " + std::to_string(track.size()) +
                          " rows, but summary.json records " + std::to_string(steps) +
                          " steps, one row each (the track.csv of another run, or cut short?)"});
  // Rows carry the time to the millisecond.
  const double end = summary["sim_time_s"].get<double>();
  if (!track.empty() && std::abs(track.back().time - end) > 0.0005 + 1e-9 * std::abs(end))
    throw io::InputError({path + ":" + std::to_string(rows.lastLine) + ": time_s " +
                          io::json::formatNumber(track.back().time) +
                          " is not the end of the run, summary.json's sim_time_s " +
                          io::json::formatNumber(end)});
  return std::move(rows.points);
}

}  // namespace

std::string scenarioFingerprint(const std::string& scenarioText) {
  uint64_t hash = 0xCBF29CE484222325ull;  // FNV-1a, 64 bits
  for (const unsigned char c : scenarioText) hash = (hash ^ c) * 0x100000001B3ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016" PRIx64, hash);
  return hex;
}

void writeRunRecord(const sim::World& world, const std::string& dir,
                    const std::string& scenarioText, const sim::RunOutputOptions& options) {
  io::ensureDirectory(dir);
  io::writeFileAtomically(dir + "/scenario.json", scenarioText);
  io::writeFileAtomically(dir + "/track.csv", sim::trackCsv(world));
  sim::writePlansJson(world, dir + "/plans.json", options.finalRoadmap);
  // Last: a summary.json there means the record it describes is there, whole.
  json summary = sim::summaryJson(world);
  summary["scenario_fingerprint"] = scenarioFingerprint(scenarioText);
  io::writeFileAtomically(dir + "/summary.json", summary.dump(2) + "\n");
}

RunRecord loadRunRecord(const std::string& dir) {
  RunRecord r;
  r.dir = dir;
  const std::string summaryPath = dir + "/summary.json";
  r.summary = readRecordJson(summaryPath);
  // A team's folder has no lone UAV's track.csv or plans.json: say so, rather than name the
  // first field of a lone UAV's summary it lacks.
  if (r.summary.contains("team"))
    throw io::InputError(
        {summaryPath + ": the record of a team's run (track-ID.csv and plans-ID.json per UAV), "
                       "not of one UAV's: `uavsim export` reads it (docs/export.md, \"A team\")"});
  checkSummary(r.summary, RecordFields(summaryPath));
  r.scenario = recordedScenario(dir, r.summary);

  const std::string plansPath = dir + "/plans.json";
  r.plans = readRecordJson(plansPath);
  checkPlans(r.plans, r.summary["replans"].size(), RecordFields(plansPath));
  r.track = readTrack(dir + "/track.csv", r.summary);
  return r;
}

}  // namespace uav::geo

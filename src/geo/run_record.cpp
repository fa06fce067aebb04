#include "geo/run_record.h"

#include <cerrno>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "geo/record_fields.h"
#include "io/atomic_file.h"
#include "io/json/json_reader.h"
#include "io/read_file.h"
#include "sim/summary.h"

namespace uav::geo {

using nlohmann::json;

namespace {

constexpr const char* kTrackHeader = "time_s,x_km,y_km,heading_deg,target,plan_id";

std::string readFile(const std::string& path) {
  try {
    return io::readWholeFile(path);
  } catch (const io::InputError& e) {
    throw io::InputError({e.problems()[0] + " (is this the --out folder of uavsim run?)"});
  }
}

json readJson(const std::string& path) {
  json j = json::parse(readFile(path), nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw io::InputError({path + ": not a JSON object"});
  return j;
}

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
  const json& moves = f.array(s, "target_moves", "");
  for (size_t i = 0; i < moves.size(); ++i) {
    const std::string at = "target_moves[" + std::to_string(i) + "]";
    const json& m = f.objectAt(moves, i, "target_moves");
    f.string(m, "target", at);
    f.number(m, "time_s", at);
    f.point(f.need(m, "to_km", at), at + ".to_km");
  }
}

// plans.json: one plan per replan of the summary, each with the fields export reads.
void checkPlans(const json& plans, size_t replans, const RecordFields& f) {
  const json& list = f.array(plans, "plans", "");
  if (list.size() != replans)
    f.fail("plans", std::to_string(list.size()) + " plans, but summary.json records " +
                        std::to_string(replans) + " replans (the plans.json of another run?)");
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string at = "plans[" + std::to_string(i) + "]";
    const json& p = f.objectAt(list, i, "plans");
    f.integer(p, "id", at);
    for (const char* key : {"kind", "reason", "target", "method"}) f.string(p, key, at);
    f.number(p, "time_s", at);
    f.number(p, "k", at);
    if (p.contains("length_km")) f.number(p, "length_km", at);
    if (p.contains("cost")) {
      const json& cost = f.object(p, "cost", at);
      for (const char* key : {"fuel", "threat", "total"})
        if (cost.contains(key)) f.number(cost, key, at + ".cost");
    }
    if (!p.contains("path")) continue;
    const json& path = f.array(p, "path", at);
    for (size_t j = 0; j < path.size(); ++j)
      f.point(path[j], at + ".path[" + std::to_string(j) + "]");
  }
}

// A field of track.csv that must be a finite number: the whole field, no "nan" or "inf".
double trackNumber(const std::string& field, const char* name, const std::string& where) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(field.c_str(), &end);
  if (field.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw io::InputError({where + ": " + name + ": \"" + field + "\" is not a finite number"});
  return v;
}

std::vector<std::string> splitCommas(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string f; std::getline(in, f, ',');) fields.push_back(f);
  if (!line.empty() && line.back() == ',') fields.push_back("");
  return fields;
}

// track.csv: its header, then one row per step with finite numbers; as many rows as the
// summary's steps, the last at its sim_time_s.
std::vector<TrackPoint> readTrack(const std::string& path, const json& summary) {
  std::istringstream csv(readFile(path));
  std::string line;
  if (!std::getline(csv, line) || line != kTrackHeader)
    throw io::InputError({path + ":1: expected the header " + kTrackHeader + ", got \"" +
                          line.substr(0, 80) + "\""});
  std::vector<TrackPoint> track;
  size_t lineNo = 1;
  while (std::getline(csv, line)) {
    const std::string where = path + ":" + std::to_string(++lineNo);
    const std::vector<std::string> f = splitCommas(line);
    if (f.size() != 6)
      throw io::InputError({where + ": expected 6 fields (" + kTrackHeader + "), got " +
                            std::to_string(f.size()) + ": \"" + line.substr(0, 80) + "\""});
    TrackPoint p;
    p.time = trackNumber(f[0], "time_s", where);
    p.km = {trackNumber(f[1], "x_km", where), trackNumber(f[2], "y_km", where)};
    trackNumber(f[3], "heading_deg", where);
    char* end = nullptr;
    std::strtol(f[5].c_str(), &end, 10);
    if (f[5].empty() || *end != '\0')
      throw io::InputError({where + ": plan_id: \"" + f[5] + "\" is not a whole number"});
    track.push_back(p);
  }
  const size_t steps = summary["steps"].get<size_t>();
  if (track.size() != steps)
    throw io::InputError({path + ": " + std::to_string(track.size()) +
                          " rows, but summary.json records " + std::to_string(steps) +
                          " steps, one row each (the track.csv of another run, or cut short?)"});
  // Rows carry the time to the millisecond.
  const double end = summary["sim_time_s"].get<double>();
  if (!track.empty() && std::abs(track.back().time - end) > 0.0005 + 1e-9 * std::abs(end))
    throw io::InputError({path + ":" + std::to_string(lineNo) + ": time_s " +
                          io::json::formatNumber(track.back().time) +
                          " is not the end of the run, summary.json's sim_time_s " +
                          io::json::formatNumber(end)});
  return track;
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
  r.summary = readJson(summaryPath);
  checkSummary(r.summary, RecordFields(summaryPath));

  const std::string scenarioPath = dir + "/scenario.json";
  const std::string scenarioText = readFile(scenarioPath);
  const std::string recorded = r.summary["scenario_fingerprint"].get<std::string>();
  const std::string actual = scenarioFingerprint(scenarioText);
  if (actual != recorded)
    throw io::InputError({scenarioPath + ": not the scenario this run flew: its fingerprint is " +
                          actual + ", summary.json records scenario_fingerprint " + recorded +
                          " (the scenario.json of another run, or edited?)"});
  r.scenario = sim::parseScenario(scenarioText, scenarioPath);

  const std::string plansPath = dir + "/plans.json";
  r.plans = readJson(plansPath);
  checkPlans(r.plans, r.summary["replans"].size(), RecordFields(plansPath));
  r.track = readTrack(dir + "/track.csv", r.summary);
  return r;
}

}  // namespace uav::geo

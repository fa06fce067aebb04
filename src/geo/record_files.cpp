#include "geo/record_files.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "io/errors.h"
#include "io/read_file.h"

namespace uav::geo {

using nlohmann::json;

namespace {

constexpr const char* kTrackHeader = "time_s,x_km,y_km,heading_deg,target,plan_id";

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

}  // namespace

std::string readRecordFile(const std::string& path) {
  try {
    return io::readWholeFile(path);
  } catch (const io::InputError& e) {
    throw io::InputError({e.problems()[0] + " (is this the --out folder of uavsim run?)"});
  }
}

json readRecordJson(const std::string& path) {
  json j = json::parse(readRecordFile(path), nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw io::InputError({path + ": not a JSON object"});
  return j;
}

sim::Scenario recordedScenario(const std::string& dir, const json& summary) {
  const std::string scenarioPath = dir + "/scenario.json";
  const std::string scenarioText = readRecordFile(scenarioPath);
  const std::string recorded = summary["scenario_fingerprint"].get<std::string>();
  const std::string actual = scenarioFingerprint(scenarioText);
  if (actual != recorded)
    throw io::InputError({scenarioPath + ": not the scenario this run flew: its fingerprint is " +
                          actual + ", summary.json records scenario_fingerprint " + recorded +
                          " (the scenario.json of another run, or edited?)"});
  return sim::parseScenario(scenarioText, scenarioPath);
}

void checkTargetMoves(const json& s, const RecordFields& f) {
  const json& moves = f.array(s, "target_moves", "");
  for (size_t i = 0; i < moves.size(); ++i) {
    const std::string at = "target_moves[" + std::to_string(i) + "]";
    const json& m = f.objectAt(moves, i, "target_moves");
    f.string(m, "target", at);
    f.number(m, "time_s", at);
    f.point(f.need(m, "to_km", at), at + ".to_km");
  }
}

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

TrackRows readTrackRows(const std::string& path) {
  std::istringstream csv(readRecordFile(path));
  std::string line;
  if (!std::getline(csv, line) || line != kTrackHeader)
    throw io::InputError({path + ":1: expected the header " + kTrackHeader + ", got \"" +
                          line.substr(0, 80) + "\""});
  TrackRows rows;
  while (std::getline(csv, line)) {
    const std::string where = path + ":" + std::to_string(++rows.lastLine);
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
    rows.points.push_back(p);
  }
  return rows;
}

}  // namespace uav::geo

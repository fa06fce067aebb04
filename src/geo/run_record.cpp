#include "geo/run_record.h"

#include <cstdio>

#include "io/read_file.h"
#include <fstream>
#include <sstream>

namespace uav::geo {

namespace {

std::string readFile(const std::string& path) {
  std::optional<std::string> text = io::readWholeFile(path);
  if (!text)
    throw sim::ScenarioError({path + ": cannot read it (is this the --out folder of uavsim run?)"});
  return std::move(*text);
}

nlohmann::json readJson(const std::string& path) {
  nlohmann::json j = nlohmann::json::parse(readFile(path), nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw sim::ScenarioError({path + ": not a JSON object"});
  return j;
}

}  // namespace

RunRecord loadRunRecord(const std::string& dir) {
  RunRecord r;
  r.dir = dir;
  r.scenario = sim::loadScenario(dir + "/scenario.json");
  r.summary = readJson(dir + "/summary.json");
  r.plans = readJson(dir + "/plans.json");
  if (!r.plans.contains("plans") || !r.plans["plans"].is_array())
    throw sim::ScenarioError({dir + "/plans.json: plans: expected an array"});
  std::istringstream csv(readFile(dir + "/track.csv"));
  std::string line;
  std::getline(csv, line);  // header
  for (size_t row = 2; std::getline(csv, line); ++row) {
    TrackPoint p;
    double x = 0, y = 0;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf", &p.time, &x, &y) != 3)
      throw sim::ScenarioError({dir + "/track.csv:" + std::to_string(row) +
                                ": expected time_s,x_km,y_km,..., got \"" + line + "\""});
    p.km = {x, y};
    r.track.push_back(p);
  }
  return r;
}

}  // namespace uav::geo

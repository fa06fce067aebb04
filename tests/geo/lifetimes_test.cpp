// Threats that come and go: each lifetime one feature, with its times, a unique feature id and,
// in KML, a TimeSpan and typed data.
#include <gtest/gtest.h>

#include <regex>
#include <set>

#include "geo/export.h"
#include "geo/recorded_run.h"
#include "geo/threat_import.h"

namespace uav::geo {
namespace {

using nlohmann::json;

/// R7 is removed at 500 s and added again at 1500 s elsewhere; S1 is removed at 2000 s; P1
/// pops up at 1000 s.
const char* kComeAndGo = R"({
  "name": "come-and-go",
  "battlefield": {"min_km": [0, 0], "max_km": [1200, 1000]},
  "uav": {"start_km": [40, 520], "heading_deg": 0, "speed_km_s": 0.25, "max_turn_deg_per_km": 60, "hit_radius_km": 2},
  "sim": {"dt_s": 4, "time_limit_s": 20000},
  "geo": {"origin_deg": [46.5, 6.6]},
  "threats": {
    "radars": [
      {"id": "R1", "position_km": [250, 800], "kill_radius_km": 60},
      {"id": "R7", "position_km": [450, 520], "kill_radius_km": 40}
    ],
    "sams": [{"id": "S1", "position_km": [750, 520], "relative_height_km": 5, "range_km": 90}]
  },
  "targets": [{"id": "T1", "position_km": [1150, 500]}],
  "events": [
    {"at_s": 500, "type": "remove_threat", "id": "R7"},
    {"at_s": 1000, "type": "add_radar", "radar": {"id": "P1", "position_km": [560, 700], "kill_radius_km": 40}},
    {"at_s": 1500, "type": "add_radar", "radar": {"id": "R7", "position_km": [900, 850], "kill_radius_km": 45}},
    {"at_s": 2000, "type": "remove_threat", "id": "S1"}
  ]
})";

class ComeAndGo : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    run_ = new RunRecord(test::recordRun(kComeAndGo, "come-and-go"));
    geo_ = new GeoReference(*run_->scenario.geo);
  }
  static void TearDownTestSuite() {
    delete geo_;
    delete run_;
  }
  static RunRecord* run_;
  static GeoReference* geo_;
};
RunRecord* ComeAndGo::run_ = nullptr;
GeoReference* ComeAndGo::geo_ = nullptr;

// remove_threat left no end time, and R7 added again gave two features both called R7.
TEST_F(ComeAndGo, EachLifetimeIsAFeatureWithItsTimesAndAUniqueId) {
  const json doc = json::parse(exportGeoJson(*run_, *geo_));
  std::set<std::string> ids;
  std::map<std::string, json> threats;  // feature id -> properties, of the threat points
  for (const json& f : doc["features"]) {
    if (!f.contains("id")) continue;
    EXPECT_TRUE(ids.insert(f["id"].get<std::string>()).second) << "a second feature " << f["id"];
    const std::string kind = f["properties"]["kind"];
    if (kind == "radar" || kind == "sam") threats[f["id"]] = f["properties"];
  }
  ASSERT_EQ(threats.size(), 5u) << "R1, R7, S1, P1 and R7's second lifetime";
  ASSERT_TRUE(threats.count("R7") && threats.count("R7#2"));
  EXPECT_EQ(threats["R7"]["id"], "R7");
  EXPECT_EQ(threats["R7"]["lifetime"], 1);
  EXPECT_EQ(threats["R7"]["appears_s"], 0.0);
  EXPECT_EQ(threats["R7"]["removed_s"], 500.0);
  EXPECT_EQ(threats["R7#2"]["id"], "R7");
  EXPECT_EQ(threats["R7#2"]["lifetime"], 2);
  EXPECT_EQ(threats["R7#2"]["appears_s"], 1500.0);
  EXPECT_TRUE(threats["R7#2"]["removed_s"].is_null()) << "still there at the end";
  EXPECT_EQ(threats["R7#2"]["kill_radius_km"], 45.0);
  EXPECT_EQ(threats["P1"]["appears_s"], 1000.0);
  EXPECT_EQ(threats["S1"]["removed_s"], 2000.0);
  EXPECT_TRUE(threats["R1"]["removed_s"].is_null());
  // The circles carry their threat's lifetime too.
  int zones = 0;
  for (const json& f : doc["features"])
    if (f["properties"]["kind"] == "kill_zone" && f["properties"]["id"] == "R7") {
      ++zones;
      const int lifetime = f["properties"]["lifetime"];
      EXPECT_EQ(f["properties"]["appears_s"], lifetime == 1 ? 0.0 : 1500.0);
    }
  EXPECT_EQ(zones, 2);
}

TEST_F(ComeAndGo, KmlHasTimeSpansAndTypedData) {
  const std::string kml = exportKml(*run_, *geo_);
  // A Schema with typed fields per kind, and each placemark's data in it.
  EXPECT_NE(kml.find("<Schema name=\"radar\" id=\"radar\">"), std::string::npos);
  EXPECT_NE(kml.find("<SimpleField name=\"kill_radius_km\" type=\"double\"/>"), std::string::npos);
  EXPECT_NE(kml.find("<SimpleField name=\"lifetime\" type=\"int\"/>"), std::string::npos);
  EXPECT_EQ(kml.find("<Data name="), std::string::npos) << "untyped data";
  // R7's first lifetime: from the start to 500 s; its second from 1500 s, open.
  const std::regex first(
      R"(<name>radar R7</name><TimeSpan><begin>1970-01-01T00:00:00Z</begin><end>1970-01-01T00:08:20Z</end></TimeSpan>)");
  const std::regex second(
      R"(<name>radar R7#2</name><TimeSpan><begin>1970-01-01T00:25:00Z</begin></TimeSpan>)");
  EXPECT_TRUE(std::regex_search(kml, first)) << kml.substr(0, 3000);
  EXPECT_TRUE(std::regex_search(kml, second));
  EXPECT_NE(kml.find("<name>kill_zone R7#2</name><TimeSpan><begin>1970-01-01T00:25:00Z</begin>"),
            std::string::npos);
  // The hit is a moment.
  EXPECT_TRUE(std::regex_search(
      kml, std::regex(
               R"(<name>hit T1</name><TimeStamp><when>1970-01-01T[0-9:.]+Z</when></TimeStamp>)")));
}

// A scenario's threats have one lifetime each: the second lifetime of R7 comes back as R7#2.
TEST_F(ComeAndGo, ItsExportImportsWithEachLifetimeAThreat) {
  namespace fs = std::filesystem;
  const fs::path path =
      fs::temp_directory_path() / ("uavsim-come-and-go-" + std::to_string(::getpid()) + ".geojson");
  std::ofstream(path) << exportGeoJson(*run_, *geo_);
  const json t = importThreats(path.string(), *run_->scenario.geo);
  fs::remove(path);
  std::vector<std::string> radars;
  for (const json& r : t["radars"]) radars.push_back(r["id"]);
  EXPECT_EQ(radars, (std::vector<std::string>{"R1", "R7", "P1", "R7#2"}));
  ASSERT_EQ(t["sams"].size(), 1u);
  EXPECT_NEAR(t["radars"][3]["position_km"][0].get<double>(), 900.0, 1e-6);
}

}  // namespace
}  // namespace uav::geo

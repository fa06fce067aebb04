// The battlefield on the Earth: the km <-> degrees mapping, the exports' content, thinning a
// track to waypoints within a tolerance, and importing threats back to the metre.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "geo/export.h"
#include "geo/geo_reference.h"
#include "geo/threat_import.h"
#include "sim/summary.h"
#include "sim/world.h"

namespace uav::geo {
namespace {

namespace fs = std::filesystem;
using planner::Vec2;

TEST(GeoReference, TheOriginIsTheOriginAndKmGoEastAndNorth) {
  const GeoReference g(sim::GeoSpec{15.0, 35.0});
  const LatLon o = g.toLatLon({0, 0});
  EXPECT_NEAR(o.latDeg, 15.0, 1e-12);
  EXPECT_NEAR(o.lonDeg, 35.0, 1e-12);
  const LatLon north = g.toLatLon({0, 111.0});  // about a degree of latitude
  EXPECT_NEAR(north.latDeg, 16.0, 0.01);
  EXPECT_NEAR(north.lonDeg, 35.0, 1e-9);
  const LatLon east = g.toLatLon({100.0, 0});
  EXPECT_GT(east.lonDeg, 35.9);
  EXPECT_NEAR(east.latDeg, 15.0, 0.01);
}

TEST(GeoReference, KmToDegreesAndBackIsExactAcrossThePapersField) {
  for (const sim::GeoSpec origin :
       {sim::GeoSpec{15, 35}, sim::GeoSpec{-60, 170}, sim::GeoSpec{0, 0}}) {
    const GeoReference g(origin);
    for (double x = -300; x <= 3700; x += 400)
      for (double y = 0; y <= 4000; y += 400) {
        const Vec2 back = g.toKm(g.toLatLon({x, y}));
        EXPECT_LT((back - Vec2(x, y)).norm(), 1e-9) << x << ", " << y;  // a micrometre
      }
  }
}

TEST(Thin, EveryPointStaysWithinTheToleranceOfTheWaypoints) {
  std::vector<Vec2> line;
  for (int i = 0; i <= 2000; ++i) {
    const double t = i * 0.01;
    line.push_back({t * 50.0, 20.0 * std::sin(t) + 3.0 * std::sin(7.0 * t)});
  }
  for (double tol : {0.01, 0.05, 0.5, 5.0}) {
    const std::vector<size_t> kept = thin(line, tol);
    ASSERT_GE(kept.size(), 2u);
    EXPECT_EQ(kept.front(), 0u);
    EXPECT_EQ(kept.back(), line.size() - 1);
    EXPECT_LT(kept.size(), line.size());
    for (size_t k = 1; k < kept.size(); ++k)
      for (size_t i = kept[k - 1]; i <= kept[k]; ++i) {
        const Vec2 a = line[kept[k - 1]], b = line[kept[k]], d = b - a;
        const double t = std::clamp((line[i] - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
        ASSERT_LE((line[i] - (a + t * d)).norm(), tol + 1e-12) << "tolerance " << tol;
      }
  }
  EXPECT_LT(thin(line, 5.0).size(), thin(line, 0.05).size());
}

/// The paper mission, run and written as `uavsim run` writes it, with a geo origin.
class PaperRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ =
        new fs::path(fs::temp_directory_path() / ("uavsim-geo-test-" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    fs::create_directories(*dir_);
    fs::copy_file("scenarios/paper-fig4.json", *dir_ / "scenario.json");
    sim::World w(sim::loadScenario((*dir_ / "scenario.json").string()));
    w.run();
    // As uavsim run writes it: summary.json records scenario.json's fingerprint.
    std::ifstream scenario(*dir_ / "scenario.json", std::ios::binary);
    writeRunRecord(w, dir_->string(), std::string(std::istreambuf_iterator<char>(scenario), {}));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  static fs::path* dir_;
};
fs::path* PaperRun::dir_ = nullptr;

TEST_F(PaperRun, GeoJsonHasEveryFeatureInLonLatOrder) {
  const RunRecord run = loadRunRecord(dir_->string());
  ASSERT_TRUE(run.scenario.geo.has_value()) << "scenarios/paper-fig4.json has a geo origin";
  const GeoReference g(*run.scenario.geo);
  const auto doc = nlohmann::json::parse(exportGeoJson(run, g));
  EXPECT_EQ(doc["type"], "FeatureCollection");
  std::map<std::string, int> kinds;
  for (const auto& f : doc["features"]) ++kinds[f["properties"]["kind"].get<std::string>()];
  EXPECT_EQ(kinds["flown_track"], 1);
  EXPECT_EQ(kinds["plan"], 6);
  EXPECT_EQ(kinds["radar"], 14);
  EXPECT_EQ(kinds["kill_zone"], 14);
  EXPECT_EQ(kinds["sam"], 6);
  EXPECT_EQ(kinds["sam_range"], 6);
  EXPECT_EQ(kinds["target"], 3);
  EXPECT_EQ(kinds["target_move"], 3);
  EXPECT_EQ(kinds["hit"], 3);
  // The start (0, 3500) km: [longitude, latitude], RFC 7946's order.
  const auto& track = doc["features"][0];
  EXPECT_EQ(track["geometry"]["type"], "LineString");
  const LatLon start = g.toLatLon({0, 3500});
  EXPECT_NEAR(track["geometry"]["coordinates"][0][0].get<double>(), start.lonDeg, 1e-7);
  EXPECT_NEAR(track["geometry"]["coordinates"][0][1].get<double>(), start.latDeg, 1e-7);
  for (const auto& f : doc["features"]) {
    if (f["geometry"]["type"] != "Polygon") continue;
    const auto& ring = f["geometry"]["coordinates"][0];
    EXPECT_EQ(ring.front(), ring.back()) << "a closed ring";
    // Counterclockwise (RFC 7946's right-hand rule): a positive area in lon/lat.
    double area = 0;
    for (size_t i = 1; i < ring.size(); ++i)
      area += ring[i - 1][0].get<double>() * ring[i][1].get<double>() -
              ring[i][0].get<double>() * ring[i - 1][1].get<double>();
    EXPECT_GT(area, 0.0);
  }
}

TEST_F(PaperRun, QgcPlanHasTheFieldsQGroundControlNeedsAndStartsAtHome) {
  const RunRecord run = loadRunRecord(dir_->string());
  const GeoReference g(*run.scenario.geo);
  QgcOptions o;
  o.toleranceM = 100;
  o.altitudeM = 3000;
  size_t n = 0;
  const auto plan = nlohmann::json::parse(exportQgcPlan(run, g, o, n));
  EXPECT_EQ(plan["fileType"], "Plan");
  EXPECT_EQ(plan["version"], 1);
  EXPECT_EQ(plan["mission"]["version"], 2);
  for (const char* key :
       {"cruiseSpeed", "firmwareType", "hoverSpeed", "items", "plannedHomePosition", "vehicleType"})
    EXPECT_TRUE(plan["mission"].contains(key)) << key;
  EXPECT_TRUE(plan["geoFence"].contains("version"));
  EXPECT_TRUE(plan["rallyPoints"].contains("version"));
  const auto& items = plan["mission"]["items"];
  ASSERT_EQ(items.size(), n);
  EXPECT_GT(n, 10u);
  EXPECT_LT(n, run.track.size() / 10);
  for (size_t i = 0; i < items.size(); ++i) {
    EXPECT_EQ(items[i]["command"], 16);
    EXPECT_EQ(items[i]["type"], "SimpleItem");
    EXPECT_EQ(items[i]["doJumpId"], int(i + 1));
    EXPECT_EQ(items[i]["params"].size(), 7u);
    EXPECT_EQ(items[i]["params"][6], 3000.0);
  }
  // Home is the start, the first waypoint; how closely the waypoints follow the track on the
  // ground: PaperOnTheGround.GeodesicLegsBetweenTheWaypointsKeepWithinTheToleranceOfTheMappedTrack.
  const LatLon start = g.toLatLon(run.scenario.uav.start);
  EXPECT_NEAR(plan["mission"]["plannedHomePosition"][0].get<double>(), start.latDeg, 1e-8);
  EXPECT_NEAR(plan["mission"]["plannedHomePosition"][1].get<double>(), start.lonDeg, 1e-8);
  EXPECT_EQ(items[0]["params"][4], plan["mission"]["plannedHomePosition"][0]);
}

TEST(ImportThreats, NamesEachBadFeatureByIndexAndProperty) {
  const fs::path path =
      fs::temp_directory_path() / ("uavsim-bad-layer-" + std::to_string(::getpid()) + ".geojson");
  std::ofstream(path) << R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [35.1, 15.2]},
     "properties": {"kind": "radar", "kill_radius_km": 50}},
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [35.2, 15.3]},
     "properties": {"kind": "radar"}},
    {"type": "Feature", "geometry": {"type": "LineString", "coordinates": [[35, 15], [36, 16]]},
     "properties": {"kind": "sam", "relative_height_km": 5}},
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [35.3, 15.1]},
     "properties": {"kind": "tank"}}]})";
  try {
    (void)importThreats(path.string(), {15, 35});
    FAIL() << "expected problems";
  } catch (const io::InputError& e) {
    const std::string all = e.what();
    EXPECT_NE(all.find("features[1].properties.kill_radius_km: required key is missing"),
              std::string::npos)
        << all;
    EXPECT_NE(all.find("features[2].geometry.type: expected \"Point\""), std::string::npos) << all;
    EXPECT_NE(all.find("features[3].properties.kind:"), std::string::npos) << all;
    EXPECT_EQ(all.find("features[0]"), std::string::npos) << all;
    EXPECT_EQ(all.find("coordinates"), std::string::npos)
        << "a line's coordinates are not judged as a point's\n"
        << all;
  }
  fs::remove(path);
}

}  // namespace
}  // namespace uav::geo

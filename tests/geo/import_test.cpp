// import-threats takes what GIS tools write: bounding boxes, 3-D points, null properties,
// uavsim's own export; and says exactly what is wrong with the rest.
#include <gtest/gtest.h>

#include "geo/export.h"
#include "geo/recorded_run.h"
#include "geo/threat_import.h"

namespace uav::geo {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// Writes text as a layer and imports it about (15 N, 35 E).
json importText(const std::string& text, const std::string& tag) {
  const fs::path path = fs::temp_directory_path() /
                        ("uavsim-import-" + tag + "-" + std::to_string(::getpid()) + ".geojson");
  std::ofstream(path) << text;
  struct Remove {
    fs::path p;
    ~Remove() { fs::remove(p); }
  } remove{path};
  return importThreats(path.string(), {15, 35});
}

/// The problems importing text reports, joined; empty when it imports.
std::string problemsOf(const std::string& text, const std::string& tag) {
  try {
    (void)importText(text, tag);
    return "";
  } catch (const io::InputError& e) {
    return e.what();
  }
}

// As ogr2ogr -lco WRITE_BBOX=YES writes it: the collection's box and each feature's.
TEST(ImportThreats, TakesBoundingBoxesOfTheCollectionAndOfEachFeature) {
  const json t = importText(R"({"type": "FeatureCollection", "name": "layer",
    "bbox": [35.1, 15.2, 35.2, 15.3],
    "features": [
    {"type": "Feature", "bbox": [35.1, 15.2, 35.1, 15.2], "properties": {"kind": "radar", "id": "EW1", "kill_radius_km": 50},
     "geometry": {"type": "Point", "coordinates": [35.1, 15.2]}},
    {"type": "Feature", "bbox": [35.2, 15.3, 0, 35.2, 15.3, 0], "properties": {"kind": "sam", "relative_height_km": 5},
     "geometry": {"type": "Point", "coordinates": [35.2, 15.3, 0]}}]})",
                            "bbox");
  ASSERT_EQ(t["radars"].size(), 1u);
  EXPECT_EQ(t["radars"][0]["id"], "EW1");
  ASSERT_EQ(t["sams"].size(), 1u);
}

TEST(ImportThreats, NamesWhatIsWrongWithABoundingBox) {
  const std::string all = problemsOf(R"({"type": "FeatureCollection", "bbox": [35.1, 15.2, 35.2],
    "features": [
    {"type": "Feature", "bbox": [35.1, 15.3, 35.2, 15.2], "properties": {"kind": "radar", "kill_radius_km": 50},
     "geometry": {"type": "Point", "coordinates": [35.1, 15.2]}},
    {"type": "Feature", "bbox": [35.1, 95, 35.2, 15.2], "properties": {"kind": "radar", "kill_radius_km": 50},
     "geometry": {"type": "Point", "coordinates": [35.1, 15.2]}},
    {"type": "Feature", "bbox": [35.1, 15.1, "x", 35.2, 15.2, 3], "properties": {"kind": "radar", "kill_radius_km": 50},
     "geometry": {"type": "Point", "coordinates": [35.1, 15.2]}}]})",
                                     "bad-bbox");
  EXPECT_NE(all.find(": bbox: expected [west, south, east, north]"), std::string::npos) << all;
  EXPECT_NE(all.find("features[0].bbox: south 15.3 is north of north 15.2"), std::string::npos)
      << all;
  EXPECT_NE(all.find("features[1].bbox[1]: south 95 is out of range [-90, 90]"), std::string::npos)
      << all;
  EXPECT_NE(all.find("features[2].bbox[2]: expected a number"), std::string::npos) << all;
}

// Any KML turned into GeoJSON has [longitude, latitude, altitude]: the altitude (m above the
// ground or the sea) is not a SAM's height above its site, so it is dropped.
TEST(ImportThreats, Takes3DPointsAndDropsTheirHeight) {
  const json t = importText(R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"kind": "sam", "id": "S1", "relative_height_km": 5},
     "geometry": {"type": "Point", "coordinates": [35.2, 15.3, 1200]}},
    {"type": "Feature", "properties": {"kind": "radar", "id": "R1", "kill_radius_km": 50},
     "geometry": {"type": "Point", "coordinates": [35, 15, 0]}}]})",
                            "3d");
  EXPECT_EQ(t["sams"][0]["relative_height_km"], 5.0);
  EXPECT_NEAR(t["radars"][0]["position_km"][0].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(t["radars"][0]["position_km"][1].get<double>(), 0.0, 1e-9);
  const std::string all = problemsOf(R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"kind": "radar", "kill_radius_km": 50},
     "geometry": {"type": "Point", "coordinates": [35, 15, 0, 7]}}]})",
                                     "4d");
  EXPECT_NE(all.find("features[0].geometry.coordinates: expected [longitude, latitude] or "
                     "[longitude, latitude, height]"),
            std::string::npos)
      << all;
}

// What a GeoPackage or QGIS round trip writes: every column on every feature, null where the
// feature has no value.
TEST(ImportThreats, TakesNullPropertiesAsAbsent) {
  const json t = importText(R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"kind": "radar", "id": "R1", "kill_radius_km": 50, "gain_km4": null,
      "range_km": null, "relative_height_km": null, "plan_id": null, "appears_s": null},
     "geometry": {"type": "Point", "coordinates": [35.1, 15.2]}},
    {"type": "Feature", "properties": {"kind": "sam", "id": null, "relative_height_km": 5, "kill_radius_km": null,
      "gain_km4": null, "range_km": 120, "plan_id": null, "appears_s": null},
     "geometry": {"type": "Point", "coordinates": [35.2, 15.3]}}]})",
                            "nulls");
  ASSERT_EQ(t["radars"].size(), 1u);
  EXPECT_FALSE(t["radars"][0].contains("gain_km4")) << "the default gain";
  ASSERT_EQ(t["sams"].size(), 1u);
  EXPECT_EQ(t["sams"][0]["id"], "S2") << "a null id is no id";
  EXPECT_EQ(t["sams"][0]["range_km"], 120.0);
  // A required property that is null is missing.
  const std::string all = problemsOf(R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"kind": "radar", "kill_radius_km": null},
     "geometry": {"type": "Point", "coordinates": [35.1, 15.2]}}]})",
                                     "null-radius");
  EXPECT_NE(all.find("features[0].properties.kill_radius_km: required key is missing"),
            std::string::npos)
      << all;
}

// A latitude of 95 was reported only as "expected [longitude, latitude]".
TEST(ImportThreats, NamesALatitudeOrALongitudeOutOfRange) {
  const std::string all = problemsOf(R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"kind": "radar", "kill_radius_km": 50},
     "geometry": {"type": "Point", "coordinates": [35.1, 95]}},
    {"type": "Feature", "properties": {"kind": "radar", "kill_radius_km": 50},
     "geometry": {"type": "Point", "coordinates": [200, 15]}},
    {"type": "Feature", "properties": {"kind": "radar", "kill_radius_km": 50},
     "geometry": {"type": "Point", "coordinates": [15.2, 135.1]}}]})",
                                     "ranges");
  EXPECT_NE(all.find("features[0].geometry.coordinates[1]: latitude 95 is out of range [-90, 90]"),
            std::string::npos)
      << all;
  EXPECT_NE(
      all.find("features[1].geometry.coordinates[0]: longitude 200 is out of range [-180, 180]"),
      std::string::npos)
      << all;
  EXPECT_NE(all.find("features[2].geometry.coordinates[1]: latitude 135.1 is out of range [-90, "
                     "90] (is the position [latitude, longitude]?"),
            std::string::npos)
      << all;
  EXPECT_EQ(all.find("features[0].geometry.coordinates[0]"), std::string::npos)
      << "the longitude is fine\n"
      << all;
}

// features[1] has no id; its default, R2, is features[0]'s explicit id: it was blamed for it.
TEST(ImportThreats, AFeatureWithoutAnIdIsNotBlamedForAnotherFeaturesId) {
  const json t = importText(R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"kind": "radar", "id": "R2", "kill_radius_km": 50},
     "geometry": {"type": "Point", "coordinates": [35.1, 15.2]}},
    {"type": "Feature", "properties": {"kind": "radar", "kill_radius_km": 40},
     "geometry": {"type": "Point", "coordinates": [35.2, 15.3]}},
    {"type": "Feature", "properties": {"kind": "radar", "kill_radius_km": 30},
     "geometry": {"type": "Point", "coordinates": [35.3, 15.4]}}]})",
                            "default-id");
  ASSERT_EQ(t["radars"].size(), 3u);
  EXPECT_EQ(t["radars"][0]["id"], "R2");
  EXPECT_EQ(t["radars"][1]["id"], "R3") << "R2 is taken: the next number free";
  EXPECT_EQ(t["radars"][2]["id"], "R4");
  // Two explicit ids alike: the later feature is named, with the earlier one.
  const std::string all = problemsOf(R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"kind": "radar", "id": "EW", "kill_radius_km": 50},
     "geometry": {"type": "Point", "coordinates": [35.1, 15.2]}},
    {"type": "Feature", "properties": {"kind": "radar", "kill_radius_km": 50},
     "geometry": {"type": "Point", "coordinates": [35.1, 15.2]}},
    {"type": "Feature", "properties": {"kind": "sam", "id": "EW", "relative_height_km": 5},
     "geometry": {"type": "Point", "coordinates": [35.2, 15.3]}}]})",
                                     "duplicate-id");
  EXPECT_NE(all.find("features[2].properties.id: \"EW\" is also the id of features[0]"),
            std::string::npos)
      << all;
  EXPECT_EQ(all.find("features[1]"), std::string::npos) << all;
}

TEST(ImportThreats, RefusesALayerInAnotherCrs) {
  const std::string all = problemsOf(R"({"type": "FeatureCollection",
    "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::32633"}}, "features": [
    {"type": "Feature", "properties": {"kind": "radar", "kill_radius_km": 50},
     "geometry": {"type": "Point", "coordinates": [35.1, 15.2]}}]})",
                                     "utm");
  EXPECT_NE(all.find(": crs: \"urn:ogc:def:crs:EPSG::32633\" is another CRS, expected WGS84 "
                     "longitude and latitude"),
            std::string::npos)
      << all;
  EXPECT_TRUE(importText(R"({"type": "FeatureCollection",
    "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:OGC:1.3:CRS84"}}, "features": []})",
                         "crs84")["radars"]
                  .empty());
}

// uavsim's own export: its radars and SAM sites come back, the rest is skipped.
TEST(ImportThreats, TakesTheProjectsOwnExport) {
  const RunRecord run = test::paperRun();
  const GeoReference g(*run.scenario.geo);
  const fs::path path =
      fs::temp_directory_path() / ("uavsim-own-export-" + std::to_string(::getpid()) + ".geojson");
  std::ofstream(path) << exportGeoJson(run, g);
  const json t = importThreats(path.string(), *run.scenario.geo);
  fs::remove(path);
  ASSERT_EQ(t["radars"].size(), run.scenario.threats.radars.size());
  ASSERT_EQ(t["sams"].size(), run.scenario.threats.sams.size());
  for (size_t i = 0; i < run.scenario.threats.radars.size(); ++i) {
    EXPECT_EQ(t["radars"][i]["id"], run.scenario.threats.radars[i].id);
    EXPECT_EQ(t["radars"][i]["kill_radius_km"].get<double>(),
              run.scenario.threats.radars[i].killRadius);
    EXPECT_EQ(t["radars"][i]["gain_km4"].get<double>(), run.scenario.threats.radars[i].gain);
  }
  for (size_t i = 0; i < run.scenario.threats.sams.size(); ++i) {
    EXPECT_EQ(t["sams"][i]["id"], run.scenario.threats.sams[i].id);
    EXPECT_EQ(t["sams"][i]["range_km"].get<double>(), run.scenario.threats.sams[i].range);
  }
}

// RFC 7946 allows "properties": null and "geometry": null; neither makes a threat.
TEST(ImportThreats, NamesNullOrWrongPropertiesAndGeometryOnce) {
  const std::string all = problemsOf(R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": null, "geometry": {"type": "Point", "coordinates": [35.1, 15.2]}},
    {"type": "Feature", "properties": [1, 2], "geometry": {"type": "Point", "coordinates": [35.1, 15.2]}},
    {"type": "Feature", "properties": {"kind": "sam", "relative_height_km": 5}, "geometry": null}]})",
                                     "nulls-and-arrays");
  EXPECT_NE(all.find("features[0].properties.kind: required key is missing"), std::string::npos)
      << all;
  EXPECT_NE(all.find("features[1].properties: expected an object, got an array"), std::string::npos)
      << all;
  EXPECT_EQ(all.find("features[1].properties.kind"), std::string::npos) << "said once\n" << all;
  EXPECT_NE(all.find("features[2].geometry: null, expected a Point"), std::string::npos) << all;
}

TEST(ImportThreats, CountsTheFeaturesOfAnExportItSkips) {
  const fs::path path =
      fs::temp_directory_path() / ("uavsim-skipped-" + std::to_string(::getpid()) + ".geojson");
  std::ofstream(path) << R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"kind": "flown_track"}, "geometry": {"type": "LineString", "coordinates": [[35, 15], [36, 16]]}},
    {"type": "Feature", "properties": {"kind": "kill_zone", "id": "R1"}, "geometry": null},
    {"type": "Feature", "properties": {"kind": "kill_zone", "id": "R2"}, "geometry": {"type": "Polygon", "coordinates": []}},
    {"type": "Feature", "properties": {"kind": "radar", "id": "R1", "kill_radius_km": 5},
     "geometry": {"type": "Point", "coordinates": [35.1, 15.2]}}]})";
  const ThreatLayer layer = importThreatLayer(path.string(), {15, 35});
  EXPECT_EQ(layer.threats["radars"].size(), 1u);
  EXPECT_EQ(layer.skipped, (std::map<std::string, size_t>{{"flown_track", 1}, {"kill_zone", 2}}));
  EXPECT_EQ(
      skippedSummary(layer, "L"),
      "L: took 1 radars and 0 SAM sites; skipped 3 features of an export that are not threats "
      "(1 flown_track, 2 kill_zone)");
  EXPECT_EQ(skippedSummary(ThreatLayer{layer.threats, {}}, "L"), "") << "nothing to say";
  fs::remove(path);
}

}  // namespace
}  // namespace uav::geo

// The exports through GDAL (Debian's gdal-bin) and back: ogr2ogr's GeoJSON with bounding boxes
// and a GeoPackage round trip import with the threats as they were; GDAL's LIBKML driver reads
// the KML's fields typed and its threats' times.
#include <gtest/gtest.h>

#include <regex>

#include "cli/run_command.h"
#include "geo/export.h"
#include "geo/recorded_run.h"

namespace uav::geo {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::CommandResult;
using test::runCommand;

class PaperThroughGdal : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / ("uavsim-gdal-" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    fs::create_directories(*dir_);
    run_ = new RunRecord(test::paperRun());
    const GeoReference g(*run_->scenario.geo);
    std::ofstream(*dir_ / "paper.geojson") << exportGeoJson(*run_, g);
    std::ofstream(*dir_ / "paper.kml") << exportKml(*run_, g);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete run_;
    delete dir_;
  }
  static std::string at(const char* name) { return (*dir_ / name).string(); }

  /// uavsim import-threats FILE --origin (the paper's) --out threats.json: its threats, and in
  /// `said` what it printed.
  static json importWithUavsim(const std::string& file, std::string& said) {
    const CommandResult r = runCommand(std::string(UAVSIM_EXE) + " import-threats " + file +
                                       " --origin -18,20 --out " + at("threats.json"));
    said = r.out;
    EXPECT_EQ(r.status, 0) << r.out;
    return json::parse(test::fileText(at("threats.json")));
  }

  /// Every threat of the scenario, in order, with its id and within a millimetre.
  static void expectTheScenariosThreats(const json& t) {
    const planner::ThreatField& field = run_->scenario.threats;
    ASSERT_EQ(t["radars"].size(), field.radars.size());
    ASSERT_EQ(t["sams"].size(), field.sams.size());
    auto near = [](const json& p, const planner::Vec2& km) {
      return (planner::Vec2(p[0].get<double>(), p[1].get<double>()) - km).norm() < 1e-6;
    };
    for (size_t i = 0; i < field.radars.size(); ++i) {
      EXPECT_EQ(t["radars"][i]["id"], field.radars[i].id);
      EXPECT_TRUE(near(t["radars"][i]["position_km"], field.radars[i].position))
          << field.radars[i].id;
      EXPECT_EQ(t["radars"][i]["kill_radius_km"].get<double>(), field.radars[i].killRadius);
    }
    for (size_t i = 0; i < field.sams.size(); ++i) {
      EXPECT_EQ(t["sams"][i]["id"], field.sams[i].id);
      EXPECT_TRUE(near(t["sams"][i]["position_km"], field.sams[i].position)) << field.sams[i].id;
      EXPECT_EQ(t["sams"][i]["relative_height_km"].get<double>(), field.sams[i].relativeHeight);
    }
  }
  static fs::path* dir_;
  static RunRecord* run_;
};
fs::path* PaperThroughGdal::dir_ = nullptr;
RunRecord* PaperThroughGdal::run_ = nullptr;

TEST_F(PaperThroughGdal, Ogr2ogrsGeoJsonWithBoundingBoxesImports) {
  const CommandResult r = runCommand("ogr2ogr -f GeoJSON -lco WRITE_BBOX=YES " +
                                     at("bbox.geojson") + " " + at("paper.geojson"));
  ASSERT_EQ(r.status, 0) << r.out;
  ASSERT_NE(test::fileText(at("bbox.geojson")).find("\"bbox\""), std::string::npos)
      << "ogr2ogr wrote boxes";
  std::string said;
  expectTheScenariosThreats(importWithUavsim(at("bbox.geojson"), said));
  // The tracks, plans, circles and targets are counted, not judged as threats.
  EXPECT_NE(
      said.find(
          "took 14 radars and 6 SAM sites; skipped 36 features of an export that are not threats "
          "(1 flown_track, 6 plan, 14 kill_zone, 6 sam_range, 3 target, 3 target_move, 3 hit)"),
      std::string::npos)
      << said;
}

// export GeoJSON -> GeoPackage -> GeoJSON: every feature comes back with every column, null
// where it had none.
TEST_F(PaperThroughGdal, AGeoPackageRoundTripImports) {
  CommandResult r = runCommand("ogr2ogr -f GPKG " + at("paper.gpkg") + " " + at("paper.geojson"));
  ASSERT_EQ(r.status, 0) << r.out;
  r = runCommand("ogr2ogr -f GeoJSON " + at("back.geojson") + " " + at("paper.gpkg"));
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string back = test::fileText(at("back.geojson"));
  ASSERT_NE(back.find("\"kill_radius_km\": null"), std::string::npos)
      << "GDAL's nulls, as expected";
  std::string said;
  expectTheScenariosThreats(importWithUavsim(at("back.geojson"), said));
  EXPECT_NE(said.find("skipped 36 features"), std::string::npos) << said;
}

TEST_F(PaperThroughGdal, LibkmlReadsTheKmlsFieldsTypedAndTheThreatsTimes) {
  const CommandResult r = runCommand("ogrinfo -ro -al " + at("paper.kml"));
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* field : {"kill_radius_km: Real", "lifetime: Integer", "plan_id: Integer",
                            "appears_s: Real", "geodesic_length_km: Real", "begin: DateTime"})
    EXPECT_NE(r.out.find(field), std::string::npos) << field << "\n" << r.out.substr(0, 3000);
  EXPECT_NE(r.out.find("kill_radius_km (Real) = 140"), std::string::npos);
  EXPECT_NE(r.out.find("begin (DateTime) = 1970/01/01 00:00:00+00"), std::string::npos);
}

}  // namespace
}  // namespace uav::geo

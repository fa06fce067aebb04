// `uavsim run --export` and `uavsim export` against GDAL's ogrinfo (Debian's gdal-bin): the
// exported GeoJSON and KML open with the expected features and geometry types; without a geo
// origin, export is bad input; `import-threats` reports bad features by index.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "cli/run_command.h"

namespace {

namespace fs = std::filesystem;
using uav::test::CommandResult;
using uav::test::runCommand;

CommandResult uavsim(const std::string& args) { return runCommand(std::string(UAVSIM_EXE) + " " + args); }

/// Geometry types of every feature ogrinfo lists, counted: {"LINESTRING": 7, ...}.
std::map<std::string, int> ogrGeometries(const fs::path& file, std::string& out) {
  const CommandResult r = runCommand("ogrinfo -ro -al -q " + file.string());
  out = r.out;
  EXPECT_EQ(r.status, 0) << r.out;
  std::map<std::string, int> count;
  const std::regex geometry(R"(^\s+(POINT|LINESTRING|POLYGON|MULTIPOLYGON|MULTILINESTRING)\b)");
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_search(line, m, geometry)) ++count[m[1]];
  }
  return count;
}

class PaperExport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One folder per process: ctest -j runs this suite's tests side by side.
    dir_ = new fs::path(fs::temp_directory_path() / ("uavsim-export-cli-" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    const CommandResult r = uavsim("run scenarios/paper-fig4.json --no-figures --out " + (*dir_ / "run").string() +
                                   " --export geojson=" + (*dir_ / "paper.geojson").string() +
                                   " --export kml=" + (*dir_ / "paper.kml").string() +
                                   " --export qgc-plan=" + (*dir_ / "paper.plan").string() + " --tolerance-m 100");
    ASSERT_EQ(r.status, 0) << r.out;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  static fs::path* dir_;
};
fs::path* PaperExport::dir_ = nullptr;

// 1 flown track + 6 plans; 14 radars, 6 SAM sites, 3 targets, 3 moves, 3 hits; 14 kill zones
// and 6 SAM ranges.
TEST_F(PaperExport, OgrinfoReadsTheGeoJsonWithEveryFeature) {
  std::string out;
  const auto g = ogrGeometries(*dir_ / "paper.geojson", out);
  EXPECT_EQ(g.at("LINESTRING"), 7) << out.substr(0, 2000);
  EXPECT_EQ(g.at("POINT"), 29);
  EXPECT_EQ(g.at("POLYGON"), 20);
  const CommandResult summary = runCommand("ogrinfo -ro -so -al " + (*dir_ / "paper.geojson").string());
  EXPECT_NE(summary.out.find("Feature Count: 56"), std::string::npos) << summary.out;
  EXPECT_NE(summary.out.find("WGS 84"), std::string::npos) << summary.out;
}

TEST_F(PaperExport, OgrinfoReadsTheKmlWithEveryFeature) {
  std::string out;
  const auto g = ogrGeometries(*dir_ / "paper.kml", out);
  EXPECT_EQ(g.at("LINESTRING"), 7) << out.substr(0, 2000);
  EXPECT_EQ(g.at("POINT"), 29);
  EXPECT_EQ(g.at("POLYGON"), 20);
}

TEST_F(PaperExport, ExportOfTheRunFolderEqualsRunExport) {
  const fs::path again = *dir_ / "again.geojson";
  const CommandResult r = uavsim("export " + (*dir_ / "run").string() + " --format geojson --out " + again.string());
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream a(*dir_ / "paper.geojson"), b(again);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(a), {}), std::string(std::istreambuf_iterator<char>(b), {}));
  const auto plan = nlohmann::json::parse(std::ifstream(*dir_ / "paper.plan"));
  EXPECT_EQ(plan["fileType"], "Plan");
  EXPECT_GT(plan["mission"]["items"].size(), 10u);
}

TEST(ExportCli, WithoutAGeoOriginExportIsBadInput) {
  const fs::path dir = fs::temp_directory_path() / "uavsim-export-nogeo";
  fs::remove_all(dir);
  CommandResult r = uavsim("run scenarios/popup-threat.json --no-figures --quiet --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.out;
  r = uavsim("export " + dir.string() + " --format kml --out " + (dir / "x.kml").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("geo: missing"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "x.kml"));
  r = uavsim("run scenarios/popup-threat.json --out " + (dir / "b").string() + " --export kml=" + (dir / "x.kml").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_FALSE(fs::exists(dir / "b")) << "checked before running";
  r = uavsim("run scenarios/paper-fig4.json --out " + (dir / "c").string() + " --export shapefile=x.shp");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("--export"), std::string::npos) << r.out;
  fs::remove_all(dir);
}

TEST(ExportCli, ImportThreatsWritesTheThreatsOrNamesTheBadFeatures) {
  const fs::path dir = fs::temp_directory_path() / "uavsim-import-cli";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "good.geojson") << R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [30.5, 20.5]},
     "properties": {"kind": "radar", "id": "EW1", "kill_radius_km": 40}},
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [30.0, 20.0]},
     "properties": {"kind": "sam", "relative_height_km": 5, "range_km": 120}}]})";
  CommandResult r = uavsim("import-threats " + (dir / "good.geojson").string() + " --origin 20,30");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto threats = nlohmann::json::parse(r.out);
  EXPECT_EQ(threats["radars"][0]["id"], "EW1");
  EXPECT_GT(threats["radars"][0]["position_km"][0].get<double>(), 50.0);  // half a degree east
  EXPECT_EQ(threats["sams"][0]["id"], "S2");
  EXPECT_NEAR(threats["sams"][0]["position_km"][0].get<double>(), 0.0, 1e-6);
  std::ofstream(dir / "bad.geojson") << R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [30.5, 20.5]},
     "properties": {"kind": "radar", "kill_radius_km": -4}}]})";
  r = uavsim("import-threats " + (dir / "bad.geojson").string() + " --origin 20,30 --out " + (dir / "t.json").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("bad.geojson: features[0].properties.kill_radius_km:"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "t.json"));
  r = uavsim("import-threats " + (dir / "good.geojson").string() + " --origin 95,30");
  EXPECT_EQ(r.status, 2) << r.out;
  fs::remove_all(dir);
}

}  // namespace

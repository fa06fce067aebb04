// `uavsim run --export` and `uavsim export` against GDAL's ogrinfo (Debian's gdal-bin): the
// exported GeoJSON and KML open with the expected features and geometry types; without a geo
// origin, export is bad input; an export that would replace the run's record or another export
// is refused before running; export checks the run folder it reads; `import-threats` reports bad
// features by index.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "cli/run_command.h"

namespace {

namespace fs = std::filesystem;
using uav::test::CommandResult;
using uav::test::runCommand;
using uav::test::slurp;
using uav::test::uavsim;

void spit(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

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
    dir_ = new fs::path(fs::temp_directory_path() /
                        ("uavsim-export-cli-" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    const CommandResult r =
        uavsim("run scenarios/paper-fig4.json --no-figures --out " + (*dir_ / "run").string() +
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
  const CommandResult summary =
      runCommand("ogrinfo -ro -so -al " + (*dir_ / "paper.geojson").string());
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
  const CommandResult r =
      uavsim("export " + (*dir_ / "run").string() + " --format geojson --out " + again.string());
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream a(*dir_ / "paper.geojson"), b(again);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(a), {}),
            std::string(std::istreambuf_iterator<char>(b), {}));
  const auto plan = nlohmann::json::parse(std::ifstream(*dir_ / "paper.plan"));
  EXPECT_EQ(plan["fileType"], "Plan");
  EXPECT_GT(plan["mission"]["items"].size(), 10u);
}

TEST(ExportCli, WithoutAGeoOriginExportIsBadInput) {
  const fs::path dir = fs::temp_directory_path() / "uavsim-export-nogeo";
  fs::remove_all(dir);
  CommandResult r =
      uavsim("run scenarios/popup-threat.json --no-figures --quiet --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.out;
  r = uavsim("export " + dir.string() + " --format kml --out " + (dir / "x.kml").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("geo: missing"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "x.kml"));
  r = uavsim("run scenarios/popup-threat.json --out " + (dir / "b").string() +
             " --export kml=" + (dir / "x.kml").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_FALSE(fs::exists(dir / "b")) << "checked before running";
  r = uavsim("run scenarios/paper-fig4.json --out " + (dir / "c").string() +
             " --export shapefile=x.shp");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("--export"), std::string::npos) << r.out;
  fs::remove_all(dir);
}

// Each refused before running: no run folder is made, nothing is written.
TEST(ExportCli, AnExportThatWouldReplaceTheRunsRecordOrAnotherExportIsRefusedBeforeRunning) {
  const fs::path dir = fs::temp_directory_path() / "uavsim-export-paths";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string d = (dir / "run").string();
  const std::string run = "run scenarios/paper-fig4.json --no-figures --quiet --out " + d;
  for (const std::string& e :
       {"geojson=" + d + "/summary.json", "kml=" + d + "/./track.csv",
        "qgc-plan=" + d + "/../run/plans.json", "geojson=" + d + "/scenario.json",
        "kml=" + d + "/figure.png", "geojson=" + d + "/leg-2.png",
        "kml=" + d + "/frames/frame-00007.png", "kml=" + d + "/.uavsim.lock",
        "kml=" + d + "/frames"}) {
    const CommandResult r = uavsim(run + " --export " + e);
    EXPECT_EQ(r.status, 2) << e << "\n" << r.out;
    EXPECT_NE(r.out.find("uavsim: --export: \"" + e + "\" would replace the run's "),
              std::string::npos)
        << r.out;
    EXPECT_FALSE(fs::exists(d)) << e << ": checked before running";
  }
  // The video, another export, the scenario being run: the same file by another spelling.
  CommandResult r = uavsim(run + " --video " + (dir / "m.mp4").string() +
                           " --export kml=" + (dir / "./m.mp4").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("would replace the --video file"), std::string::npos) << r.out;
  const std::string x = (dir / "x.json").string(), sameX = (dir / "sub/../x.json").string();
  r = uavsim(run + " --export geojson=" + x + " --export kml=" + sameX);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("\"geojson=" + x + "\" and \"kml=" + sameX + "\" are one file"),
            std::string::npos)
      << r.out;
  fs::copy_file("scenarios/paper-fig4.json", dir / "s.json");
  r = uavsim("run " + (dir / "s.json").string() + " --no-figures --out " + d +
             " --export geojson=" + (dir / "s.json").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("would replace the scenario file being run"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(dir / "s.json"), slurp("scenarios/paper-fig4.json"));
  EXPECT_FALSE(fs::exists(d));

  // `export` into its own run folder's record: refused, the record as it was.
  r = uavsim(run);
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string summary = slurp(d + "/summary.json");
  r = uavsim("export " + d + " --format geojson --out " + d + "/summary.json");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(
      r.out.find("uavsim: --out: " + d + "/summary.json would replace the run's summary.json"),
      std::string::npos)
      << r.out;
  EXPECT_EQ(slurp(d + "/summary.json"), summary);
  fs::remove_all(dir);
}

/// One run of the paper mission; each test exports a copy of it, spoilt one way.
class ExportChecks : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    base_ = new fs::path(fs::temp_directory_path() /
                         ("uavsim-export-checks-" + std::to_string(::getpid())));
    fs::remove_all(*base_);
    const CommandResult r = uavsim("run scenarios/paper-fig4.json --no-figures --quiet --out " +
                                   (*base_ / "run").string());
    ASSERT_EQ(r.status, 0) << r.out;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*base_);
    delete base_;
  }
  /// A fresh copy of the run folder.
  static fs::path copy(const std::string& name) {
    const fs::path d = *base_ / name;
    fs::remove_all(d);
    fs::copy(*base_ / "run", d, fs::copy_options::recursive);
    return d;
  }
  /// Exports `dir` in every format: each refused (exit 2) with `message`, nothing written.
  static void expectRefused(const fs::path& dir, const std::string& message) {
    for (const char* format : {"geojson", "kml", "qgc-plan"}) {
      const fs::path out = *base_ / (dir.filename().string() + "." + format);
      const CommandResult r =
          uavsim("export " + dir.string() + " --format " + format + " --out " + out.string());
      EXPECT_EQ(r.status, 2) << format << "\n" << r.out;
      EXPECT_NE(r.out.find(message), std::string::npos) << format << "\n" << r.out;
      EXPECT_FALSE(fs::exists(out)) << format;
    }
  }
  /// track.csv's lines.
  static std::vector<std::string> trackLines(const fs::path& dir) {
    std::istringstream in(slurp(dir / "track.csv"));
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }
  static void writeTrack(const fs::path& dir, const std::vector<std::string>& lines) {
    std::string text;
    for (const std::string& l : lines) text += l + "\n";
    spit(dir / "track.csv", text);
  }
  static fs::path* base_;
};
fs::path* ExportChecks::base_ = nullptr;

TEST_F(ExportChecks, TheRunFolderAsRunWroteItExports) {
  const CommandResult r = uavsim("export " + (*base_ / "run").string() +
                                 " --format qgc-plan --out " + (*base_ / "run.plan").string());
  EXPECT_EQ(r.status, 0) << r.out;
}

// nan became [null, null] in GeoJSON and null lat/lon waypoints in the .plan.
TEST_F(ExportChecks, ANonFiniteNumberInTheTrackIsRefusedNamingTheLine) {
  for (const char* bad : {"nan", "inf", "-inf", "1e999"}) {
    const fs::path d = copy(std::string("nan-") + (bad[0] == '-' ? "minus" : "") +
                            (bad[0] == '-' ? bad + 1 : bad));
    std::vector<std::string> lines = trackLines(d);
    const size_t comma = lines[4].find(',');
    lines[4] = lines[4].substr(0, comma + 1) + bad + lines[4].substr(lines[4].find(',', comma + 1));
    writeTrack(d, lines);
    expectRefused(d, d.string() + "/track.csv:5: x_km: \"" + bad + "\" is not a finite number");
  }
}

// A header-only track.csv exported a one-waypoint plan.
TEST_F(ExportChecks, AShortTrackIsRefusedAgainstTheStepsOfTheSummary) {
  const fs::path d = copy("header-only");
  const std::vector<std::string> lines = trackLines(d);
  const size_t steps = nlohmann::json::parse(slurp(d / "summary.json"))["steps"].get<size_t>();
  ASSERT_EQ(lines.size(), steps + 1);
  writeTrack(d, {lines[0]});
  expectRefused(d, d.string() + "/track.csv: 0 rows, but summary.json records " +
                       std::to_string(steps) + " steps");
  const fs::path cut = copy("cut");
  writeTrack(cut, std::vector<std::string>(lines.begin(), lines.end() - 1));
  expectRefused(cut, cut.string() + "/track.csv: " + std::to_string(steps - 1) +
                         " rows, but summary.json records");
}

// A scenario.json of another scenario was drawn with this run's track.
TEST_F(ExportChecks, AScenarioJsonOfAnotherScenarioIsRefusedByTheSummarysFingerprint) {
  const fs::path d = copy("other-scenario");
  nlohmann::json other = nlohmann::json::parse(slurp(d / "scenario.json"));
  other["name"] = "another";
  other["threats"]["radars"][0]["position_km"][0] = 100.0;
  spit(d / "scenario.json", other.dump(2));
  expectRefused(d,
                d.string() + "/scenario.json: not the scenario this run flew: its fingerprint is ");
  // Even one byte more (a trailing newline) is another file.
  const fs::path edited = copy("edited-scenario");
  spit(edited / "scenario.json", slurp(edited / "scenario.json") + "\n");
  expectRefused(edited, ", summary.json records scenario_fingerprint ");
  const fs::path without = copy("no-fingerprint");
  nlohmann::json summary = nlohmann::json::parse(slurp(without / "summary.json"));
  summary.erase("scenario_fingerprint");
  spit(without / "summary.json", summary.dump(2));
  expectRefused(without, without.string() + "/summary.json: scenario_fingerprint: missing");
}

// Fields export reads, with another type or not finite: bad input naming the file and the field
// (before: a null coordinate in the output, or "uavsim: error: [json.exception...]", exit 1).
TEST_F(ExportChecks, BadFieldsOfTheSummaryPlansAndTrackAreBadInputNamingThem) {
  struct Case {
    std::string name, file;
    std::function<void(nlohmann::json&)> spoil;
    std::string message;
  };
  const std::vector<Case> cases{
      {"plan-null-point", "plans.json",
       [](nlohmann::json& j) {
         j["plans"][0]["path"][3] = {nullptr, nullptr};
       },
       "/plans.json: plans[0].path[3]: expected [x, y] in km, two finite numbers, got [null,null]"},
      {"plan-string-id", "plans.json", [](nlohmann::json& j) { j["plans"][1]["id"] = "two"; },
       "/plans.json: plans[1].id: expected a whole number, got \"two\""},
      {"plans-missing", "plans.json", [](nlohmann::json& j) { j["plans"].erase(5); },
       "/plans.json: plans: 5 plans, but summary.json records 6 replans"},
      {"summary-time", "summary.json", [](nlohmann::json& j) { j["sim_time_s"] = "late"; },
       "/summary.json: sim_time_s: expected a finite number, got \"late\""},
      {"summary-hit", "summary.json",
       [](nlohmann::json& j) { j["targets"][2]["hit_position_km"] = {1.0}; },
       "/summary.json: targets[2].hit_position_km: expected [x, y] in km"},
      {"summary-move", "summary.json",
       [](nlohmann::json& j) { j["target_moves"][0]["to_km"] = nullptr; },
       "/summary.json: target_moves[0].to_km: expected [x, y] in km"},
      {"summary-steps", "summary.json", [](nlohmann::json& j) { j["steps"] = -3; },
       "/summary.json: steps: expected a whole number >= 0, got -3"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path d = copy(c.name);
    nlohmann::json j = nlohmann::json::parse(slurp(d / c.file));
    c.spoil(j);
    spit(d / c.file, j.dump());
    expectRefused(d, d.string() + c.message);
  }
  // track.csv: another header, a row short of a field, a plan_id that is not a number, rows of
  // another run that end before the summary's end.
  const fs::path header = copy("track-header");
  std::vector<std::string> lines = trackLines(header);
  writeTrack(header, [&] {
    auto l = lines;
    l[0] = "t,x,y";
    return l;
  }());
  expectRefused(
      header, header.string() +
                  "/track.csv:1: expected the header time_s,x_km,y_km,heading_deg,target,plan_id");
  const fs::path shortRow = copy("track-short-row");
  writeTrack(shortRow, [&] {
    auto l = lines;
    l[9] = "36.000,1.0,2.0";
    return l;
  }());
  expectRefused(shortRow, shortRow.string() + "/track.csv:10: expected 6 fields");
  const fs::path planId = copy("track-plan-id");
  writeTrack(planId, [&] {
    auto l = lines;
    l[2] = l[2].substr(0, l[2].rfind(',') + 1) + "x";
    return l;
  }());
  expectRefused(planId, planId.string() + "/track.csv:3: plan_id: \"x\" is not a whole number");
  const fs::path ends = copy("track-ends-early");
  writeTrack(ends, [&] {
    auto l = lines;
    l.back() = "1.000" + l.back().substr(l.back().find(','));
    return l;
  }());
  expectRefused(ends, ends.string() + "/track.csv:" + std::to_string(lines.size()) +
                          ": time_s 1 is not the end of the run");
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
  r = uavsim("import-threats " + (dir / "bad.geojson").string() + " --origin 20,30 --out " +
             (dir / "t.json").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("bad.geojson: features[0].properties.kill_radius_km:"), std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(dir / "t.json"));
  r = uavsim("import-threats " + (dir / "good.geojson").string() + " --origin 95,30");
  EXPECT_EQ(r.status, 2) << r.out;
  fs::remove_all(dir);
}

}  // namespace

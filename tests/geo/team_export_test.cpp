// A team's run exported (docs/export.md, "A team"): the GeoJSON has each UAV's track, plans and
// hits tagged with its id, on the battlefield's ground; the KML a Folder per UAV; `uavsim export`
// of the team's folder writes the bytes `run --export` did and refuses a folder missing a UAV's
// file; and a lone UAV's export is the one it was before teams exported.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "cli/run_command.h"
#include "geo/export.h"
#include "geo/geo_reference.h"
#include "geo/recorded_run.h"
#include "geo/team_record.h"
#include "geo/threat_lifetimes.h"
#include "io/errors.h"
#include "scenario/scenario.h"

namespace uav::geo {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;
using planner::Vec2;
using test::CommandResult;
using test::slurp;
using test::uavsim;

constexpr const char* kScenario = "scenarios/team-popup-loss.json";

/// A track-ID.csv's positions, km.
std::vector<Vec2> csvTrack(const fs::path& file) {
  std::istringstream in(slurp(file));
  std::vector<Vec2> out;
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string t, x, y;
    std::getline(row, t, ',');
    std::getline(row, x, ',');
    std::getline(row, y, ',');
    out.push_back({std::stod(x), std::stod(y)});
  }
  return out;
}

/// Every position of a GeoJSON geometry, [lon, lat].
std::vector<LatLon> positionsOf(const ordered_json& geometry) {
  std::vector<LatLon> out;
  auto add = [&](const ordered_json& p) {
    out.push_back({p[1].get<double>(), p[0].get<double>()});
  };
  const std::string type = geometry["type"];
  if (type == "Point") add(geometry["coordinates"]);
  if (type == "LineString")
    for (const ordered_json& p : geometry["coordinates"]) add(p);
  if (type == "Polygon")
    for (const ordered_json& ring : geometry["coordinates"])
      for (const ordered_json& p : ring) add(p);
  return out;
}

/// A KML's placemarks, each one line, by the Folder they are in ("" outside every folder), and
/// the `uav` each one's data carries ("" for none).
struct KmlPlacemarks {
  std::vector<std::string> folders;                         ///< in order
  std::map<std::string, std::vector<std::string>> uavTags;  ///< folder -> a tag per placemark
};
KmlPlacemarks kmlPlacemarks(const std::string& kml) {
  // Found line by line: a flown track's placemark is a line of some 200 KB, too long for
  // std::regex.
  KmlPlacemarks out;
  std::istringstream in(kml);
  std::string folder;
  const std::string open = "<Folder><name>", tag = "<SimpleData name=\"uav\">";
  for (std::string line; std::getline(in, line);) {
    if (line.starts_with(open)) {
      folder = line.substr(open.size(), line.find('<', open.size()) - open.size());
      out.folders.push_back(folder);
    } else if (line == "</Folder>") {
      folder.clear();
    } else if (line.starts_with("<Placemark>")) {
      const size_t at = line.find(tag);
      out.uavTags[folder].push_back(
          at == std::string::npos
              ? ""
              : line.substr(at + tag.size(), line.find('<', at + tag.size()) - at - tag.size()));
    }
  }
  return out;
}

/// team-popup-loss (3 UAVs, UAV-3 destroyed by a pop-up) run once with every export.
class TeamExport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One folder per process: ctest -j runs this suite's tests side by side.
    dir_ = new fs::path(fs::temp_directory_path() /
                        ("uavsim-team-export-" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    const CommandResult r =
        uavsim(std::string("run ") + kScenario + " --no-figures --quiet" + " --out " + at("run") +
               " --export geojson=" + at("team.geojson") + " --export kml=" + at("team.kml") +
               " --export qgc-plan=" + at("plans"));
    ASSERT_EQ(r.status, 0) << r.out;
    scenario_ = new sim::Scenario(sim::loadScenario(kScenario));
    summary_ = new json(json::parse(slurp(*dir_ / "run" / "summary.json")));
    geojson_ = new ordered_json(ordered_json::parse(slurp(*dir_ / "team.geojson")));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete scenario_;
    delete summary_;
    delete geojson_;
  }
  static std::string at(const std::string& name) { return (*dir_ / name).string(); }

  /// The GeoJSON features carrying `uav` == id ("" for those with no `uav`: the field's).
  static std::vector<ordered_json> featuresOf(const std::string& id) {
    std::vector<ordered_json> out;
    for (const ordered_json& f : (*geojson_)["features"])
      if (f["properties"].value("uav", "") == id) out.push_back(f);
    return out;
  }

  static fs::path* dir_;
  static sim::Scenario* scenario_;
  static json* summary_;
  static ordered_json* geojson_;
};
fs::path* TeamExport::dir_ = nullptr;
sim::Scenario* TeamExport::scenario_ = nullptr;
json* TeamExport::summary_ = nullptr;
ordered_json* TeamExport::geojson_ = nullptr;

TEST_F(TeamExport, EveryUavHasItsFlownTrackPlansAndHitsTaggedWithItsId) {
  const json& sections = (*summary_)["uavs"];
  ASSERT_EQ(sections.size(), scenario_->uavs.size());
  size_t uavFeatures = 0, hits = 0;
  std::set<std::string> statuses;
  for (size_t i = 0; i < sections.size(); ++i) {
    const std::string id = scenario_->uavs[i].id;
    SCOPED_TRACE(id);
    ASSERT_EQ(sections[i]["id"], id);
    const json plans = json::parse(slurp(*dir_ / "run" / ("plans-" + id + ".json")))["plans"];
    std::vector<int> planIds, exportedPlanIds;
    for (const json& p : plans)
      if (p.contains("path") && p["path"].size() >= 2) planIds.push_back(p["id"]);
    std::map<std::string, int> kinds;
    for (const ordered_json& f : featuresOf(id)) {
      const ordered_json& p = f["properties"];
      ++kinds[p["kind"]];
      // `uav` right after `kind`, as the KML's schema declares it.
      EXPECT_EQ(std::next(p.begin()).key(), "uav");
      if (p["kind"] == "plan") exportedPlanIds.push_back(p["plan_id"]);
      if (p["kind"] == "flown_track") {
        EXPECT_EQ(p["status"], sections[i]["status"]);
        EXPECT_EQ(p["length_km"], sections[i]["track"]["length_km"]);
        statuses.insert(p["status"].get<std::string>());
      }
    }
    EXPECT_EQ(kinds.size(), sections[i]["hits"].empty() ? 2u : 3u);  // nothing else is a UAV's
    EXPECT_EQ(kinds["flown_track"], 1);
    EXPECT_EQ(exportedPlanIds, planIds);
    EXPECT_GE(planIds.size(), 1u);
    EXPECT_EQ(kinds["hit"], int(sections[i]["hits"].size()));
    uavFeatures += featuresOf(id).size();
    hits += sections[i]["hits"].size();
  }
  EXPECT_TRUE(statuses.count("destroyed")) << "UAV-3 is lost to the pop-up";
  // Every strike is a hit of the UAV that made it: as many as the targets' attackers.
  size_t attackers = 0;
  for (const json& t : (*summary_)["targets"]) attackers += t["attacked_by"].size();
  EXPECT_EQ(hits, attackers);
  EXPECT_GT(hits, 0u);

  // The field once: every threat lifetime, target and move, none with a `uav`.
  const std::vector<ordered_json> field = featuresOf("");
  EXPECT_EQ(uavFeatures + field.size(), (*geojson_)["features"].size());
  std::map<std::string, size_t> kinds;
  for (const ordered_json& f : field) ++kinds[f["properties"]["kind"]];
  size_t radars = 0, sams = 0;
  for (const ThreatLifetime& t : threatLifetimes(*scenario_)) ++(t.sam ? sams : radars);
  EXPECT_EQ(kinds["radar"], radars);
  EXPECT_EQ(kinds["sam"], sams);
  EXPECT_EQ(kinds["target"], scenario_->targets.size());
  EXPECT_EQ(kinds["target_move"], (*summary_)["target_moves"].size());
  EXPECT_EQ(kinds.count("flown_track") + kinds.count("plan") + kinds.count("hit"), 0u);
}

TEST_F(TeamExport, CoordinatesLieOnTheBattlefieldAndEachTrackIsItsCsvRowsFromItsStart) {
  const GeoReference geo(*scenario_->geo);
  const planner::Rect& field = scenario_->threats.battlefield;
  size_t checked = 0;
  for (const ordered_json& f : (*geojson_)["features"]) {
    const ordered_json& p = f["properties"];
    // A circle reaches its radius past the threat; everything else is on the field.
    const double slack = p.value("kill_radius_km", 0.0) + p.value("range_km", 0.0) + 1e-3;
    for (const LatLon& q : positionsOf(f["geometry"])) {
      ASSERT_TRUE(q.latDeg >= -90 && q.latDeg <= 90 && q.lonDeg >= -180 && q.lonDeg <= 180)
          << p.dump();
      const Vec2 km = geo.toKm(q);
      ASSERT_TRUE(field.contains(km, slack)) << p.dump() << " at " << km.transpose();
      ++checked;
    }
  }
  EXPECT_GT(checked, 10000u);
  for (const sim::UavSpec& uav : scenario_->uavs) {
    SCOPED_TRACE(uav.id);
    const std::vector<Vec2> rows = csvTrack(*dir_ / "run" / ("track-" + uav.id + ".csv"));
    for (const ordered_json& f : featuresOf(uav.id)) {
      if (f["properties"]["kind"] != "flown_track") continue;
      const std::vector<LatLon> line = positionsOf(f["geometry"]);
      ASSERT_EQ(line.size(), rows.size() + 1);
      // Degrees printed to 8 decimals come back within a millimetre (docs/export.md).
      EXPECT_LT((geo.toKm(line[0]) - uav.start).norm(), 1e-6);
      for (size_t k = 0; k < rows.size(); ++k)
        ASSERT_LT((geo.toKm(line[k + 1]) - rows[k]).norm(), 1e-6) << "row " << k + 1;
    }
  }
}

TEST_F(TeamExport, TheKmlHasAFolderPerUavHoldingItsPlacemarksAndTheFieldOnceOutside) {
  const std::string kml = slurp(at("team.kml"));
  const KmlPlacemarks placemarks = kmlPlacemarks(kml);
  std::vector<std::string> ids;
  for (const sim::UavSpec& u : scenario_->uavs) ids.push_back(u.id);
  EXPECT_EQ(placemarks.folders, ids);
  for (const std::string& id : ids) {
    SCOPED_TRACE(id);
    // Each of its features, every one tagged with it.
    ASSERT_TRUE(placemarks.uavTags.count(id)) << "no placemark in the folder";
    const std::vector<std::string>& tags = placemarks.uavTags.at(id);
    EXPECT_EQ(tags.size(), featuresOf(id).size());
    EXPECT_EQ(std::count(tags.begin(), tags.end(), id), std::ptrdiff_t(tags.size()));
  }
  // Outside the folders: the field's placemarks, each once, none a UAV's.
  ASSERT_TRUE(placemarks.uavTags.count("")) << "no placemark outside the folders";
  const std::vector<std::string>& outside = placemarks.uavTags.at("");
  EXPECT_EQ(outside.size(), featuresOf("").size());
  EXPECT_EQ(std::count(outside.begin(), outside.end(), ""), std::ptrdiff_t(outside.size()));
  EXPECT_NE(kml.find("<Schema name=\"flown_track\" id=\"flown_track\"><SimpleField name=\"kind\" "
                     "type=\"string\"/><SimpleField name=\"uav\" type=\"string\"/><SimpleField "
                     "name=\"status\" type=\"string\"/>"),
            std::string::npos);
  // GDAL's LIBKML driver reads each folder as a layer of its own, with the UAV's features.
  const CommandResult info = test::runCommand("ogrinfo -ro -so " + at("team.kml"));
  ASSERT_EQ(info.status, 0) << info.out;
  for (const std::string& id : ids)
    EXPECT_TRUE(std::regex_search(info.out, std::regex("\\d+: " + id + "\\b"))) << info.out;
  const CommandResult layer = test::runCommand("ogrinfo -ro -so " + at("team.kml") + " UAV-1");
  EXPECT_NE(layer.out.find("Feature Count: " + std::to_string(featuresOf("UAV-1").size())),
            std::string::npos)
      << layer.out;
}

TEST_F(TeamExport, ExportOfTheRunFolderWritesTheBytesOfTheRunsExports) {
  for (const char* format : {"geojson", "kml"}) {
    const std::string again = at(std::string("again.") + format);
    const CommandResult r =
        uavsim("export " + at("run") + " --format " + format + " --out " + again);
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_NE(r.out.find(again + ": " + format + " of team-popup-loss (3 UAVs)"), std::string::npos)
        << r.out;
    EXPECT_EQ(slurp(again), slurp(at(std::string("team.") + format))) << format;
  }
  const CommandResult r =
      uavsim("export " + at("run") + " --format qgc-plan --out " + at("again-plans"));
  ASSERT_EQ(r.status, 0) << r.out;
  size_t plans = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(at("plans"))) {
    const fs::path again = *dir_ / "again-plans" / e.path().filename();
    EXPECT_EQ(slurp(again), slurp(e.path())) << again;
    EXPECT_NE(r.out.find(again.string() + ": qgc-plan of "), std::string::npos) << r.out;
    ++plans;
  }
  EXPECT_EQ(plans, scenario_->uavs.size());  // every UAV of this run set off
  // The lone UAV's reader names the team's folder for what it is (Python's export reads it).
  try {
    loadRunRecord(at("run"));
    ADD_FAILURE() << "a team's folder read as a lone UAV's";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the record of a team's run"), std::string::npos)
        << e.what();
  }
}

// Each refused with exit status 2, naming the file, and nothing written.
TEST_F(TeamExport, AFolderMissingOrSpoilingAUavsFileIsRefusedNamingIt) {
  auto copy = [&](const std::string& name) {
    const fs::path d = *dir_ / name;
    fs::remove_all(d);
    fs::copy(*dir_ / "run", d, fs::copy_options::recursive);
    return d;
  };
  auto expectRefused = [&](const fs::path& d, const std::string& message) {
    for (const char* format : {"geojson", "kml", "qgc-plan"}) {
      const fs::path out = *dir_ / (d.filename().string() + "-out." + format);
      const CommandResult r =
          uavsim("export " + d.string() + " --format " + format + " --out " + out.string());
      EXPECT_EQ(r.status, 2) << format << "\n" << r.out;
      EXPECT_NE(r.out.find(d.string() + message), std::string::npos) << format << "\n" << r.out;
      EXPECT_FALSE(fs::exists(out)) << format;
    }
  };
  const fs::path missing = copy("missing-track");
  fs::remove(missing / "track-UAV-2.csv");
  expectRefused(missing, "/track-UAV-2.csv: cannot read the file");

  const fs::path plans = copy("short-plans");
  json p = json::parse(slurp(plans / "plans-UAV-1.json"));
  const size_t replans = p["plans"].size();
  p["plans"].erase(0);
  std::ofstream(plans / "plans-UAV-1.json") << p.dump();
  expectRefused(plans, "/plans-UAV-1.json: plans: " + std::to_string(replans - 1) +
                           " plans, but summary.json records " + std::to_string(replans));

  const fs::path other = copy("other-uavs-plans");
  json q = json::parse(slurp(other / "plans-UAV-1.json"));
  q["uav"] = "UAV-2";
  std::ofstream(other / "plans-UAV-1.json") << q.dump();
  expectRefused(other, "/plans-UAV-1.json: uav: \"UAV-2\", but the file is UAV-1's");

  const fs::path hit = copy("bad-hit");
  json s = json::parse(slurp(hit / "summary.json"));
  s["uavs"][0]["hits"][0]["position_km"] = nullptr;
  std::ofstream(hit / "summary.json") << s.dump(2);
  expectRefused(hit, "/summary.json: uavs[0].hits[0].position_km: expected [x, y] in km");

  // The last row's time after the run's end.
  const fs::path late = copy("late-row");
  std::string rows = slurp(late / "track-UAV-3.csv");
  const size_t lastRow = rows.rfind('\n', rows.size() - 2) + 1;  // the file ends in a newline
  rows = rows.substr(0, lastRow) + "99999.000" + rows.substr(rows.find(',', lastRow));
  std::ofstream(late / "track-UAV-3.csv") << rows;
  expectRefused(late,
                "/track-UAV-3.csv:" + std::to_string(std::count(rows.begin(), rows.end(), '\n')) +
                    ": time_s 99999 is after the end of the run, summary.json's sim_time_s");

  // A qgc-plan folder that is a file, and a team without a geo origin: before running.
  std::ofstream(at("a-file")) << "mine";
  CommandResult r = uavsim(std::string("run ") + kScenario + " --out " + at("not-run") +
                           " --export qgc-plan=" + at("a-file"));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("a team's plans go into a folder"), std::string::npos) << r.out;
  r = uavsim("export " + at("run") + " --format qgc-plan --out " + at("a-file"));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_EQ(slurp(at("a-file")), "mine");
  json noGeo = json::parse(slurp(kScenario));
  noGeo.erase("geo");
  std::ofstream(at("no-geo.json")) << noGeo.dump(2);
  r = uavsim("run " + at("no-geo.json") + " --out " + at("not-run") +
             " --export kml=" + at("x.kml"));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("geo: missing"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(at("not-run")));
  EXPECT_FALSE(fs::exists(at("x.kml")));
}

// The lone UAV's export, as before the team's was built: its bytes (FNV-1a, the digest
// summary.json's scenario_fingerprint uses), no `uav` property, no Folder. A change of the paper
// mission itself changes them too: then check the diff and take the new digests.
TEST(LoneExport, ThePapersGeoJsonAndKmlAreTheBytesTheyWereBeforeTeamsExported) {
  const RunRecord run = test::paperRun();
  const GeoReference geo(*run.scenario.geo);
  const std::string geojson = exportGeoJson(run, geo), kml = exportKml(run, geo);
  EXPECT_EQ(scenarioFingerprint(geojson), "8d5c8cfaa1a8bbd8");
  EXPECT_EQ(geojson.size(), 877641u);
  EXPECT_EQ(scenarioFingerprint(kml), "0fa32bd8e611fac4");
  EXPECT_EQ(kml.size(), 831594u);
  EXPECT_EQ(geojson.find("\"uav\""), std::string::npos);
  EXPECT_EQ(kml.find("<Folder>"), std::string::npos);
  EXPECT_EQ(kml.find("name=\"uav\""), std::string::npos);
}

}  // namespace
}  // namespace uav::geo

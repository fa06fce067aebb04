// `uavsim run`, `render` and `validate` on a team's scenario: the team's files, frames and a
// video, the figure, a .plan per UAV (GeoJSON and KML of a team: tests/geo/team_export_test.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/run_command.h"
#include "render/png_reader.h"

namespace uav {
namespace {

namespace fs = std::filesystem;
using test::uavsim;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("uavsim-team-cli-test-" + name);
  fs::remove_all(d);
  return d;
}

nlohmann::json readJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

TEST(TeamCli, RunWritesTheTeamsRecordFramesAndFigure) {
  const fs::path out = scratch("run");
  const auto r = uavsim("run scenarios/team-crossing-routes.json --out " + out.string() +
                        " --frames --frame-every 400");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("4/4 targets hit by 4 UAVs"), std::string::npos) << r.out;
  const nlohmann::json summary = readJson(out / "summary.json");
  EXPECT_EQ(summary["outcome"], "all_targets_hit");
  EXPECT_EQ(summary["team"]["uavs"], 4);
  EXPECT_EQ(summary["uavs"].size(), 4u);
  EXPECT_TRUE(summary.contains("scenario_fingerprint"));
  EXPECT_GE(summary["team"]["min_separation_km"].get<double>(), 5.0);
  const nlohmann::json allocations = readJson(out / "allocations.json");
  EXPECT_EQ(allocations["allocations"][0]["cause"], "start");
  for (const std::string id : {"UAV-1", "UAV-2", "UAV-3", "UAV-4"}) {
    EXPECT_TRUE(fs::exists(out / ("track-" + id + ".csv"))) << id;
    EXPECT_EQ(readJson(out / ("plans-" + id + ".json"))["uav"], id);
  }
  const render::Image figure = render::readPng((out / "figure.png").string());
  EXPECT_EQ(figure.width, 1024);
  // Frames every 400 steps and the last: at least two, each a whole picture.
  EXPECT_TRUE(fs::exists(out / "frames" / "frame-00000.png"));
  EXPECT_TRUE(fs::exists(out / "frames" / "frame-00001.png"));
  // The folder is one run's: running another scenario into it needs --force, which removes
  // the team's files too.
  const auto again = uavsim("run scenarios/paper-fig4.json --out " + out.string() + " --quiet");
  EXPECT_EQ(again.status, 2) << again.out;
  EXPECT_NE(again.out.find("allocations.json"), std::string::npos) << again.out;
  ASSERT_EQ(uavsim("run scenarios/paper-fig4.json --out " + out.string() +
                   " --quiet --no-figures --force")
                .status,
            0);
  EXPECT_FALSE(fs::exists(out / "track-UAV-1.csv"));
  EXPECT_FALSE(fs::exists(out / "allocations.json"));
  fs::remove_all(out);
}

TEST(TeamCli, RenderDrawsATeamsFrameAndValidateNamesTheTeam) {
  const fs::path out = scratch("render");
  fs::create_directories(out);
  const auto r =
      uavsim("render scenarios/team-popup-loss.json --at 7000 --out " + (out / "f.png").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("at t = 7000 s"), std::string::npos) << r.out;
  EXPECT_EQ(render::readPng((out / "f.png").string()).height, 1024);
  const auto v = uavsim("validate scenarios/team-popup-loss.json");
  EXPECT_EQ(v.status, 0);
  EXPECT_NE(v.out.find("a team of 3 UAVs"), std::string::npos) << v.out;
  fs::remove_all(out);
}

TEST(TeamCli, EachUavGetsAQGroundControlPlanWithTheKeysItRequires) {
  const fs::path out = scratch("plans"), plans = scratch("plans-dir");
  const auto r = uavsim("run scenarios/team-popup-loss.json --out " + out.string() +
                        " --no-figures --export qgc-plan=" + plans.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json scenario = readJson("scenarios/team-popup-loss.json");
  const nlohmann::json summary = readJson(out / "summary.json");
  for (const auto& uav : scenario["uavs"]) {
    const std::string id = uav["id"];
    const fs::path file = plans / (id + ".plan");
    ASSERT_TRUE(fs::exists(file)) << id;
    EXPECT_NE(r.out.find(file.string() + ": qgc-plan of " + id), std::string::npos) << r.out;
    const nlohmann::json plan = readJson(file);
    EXPECT_EQ(plan["fileType"], "Plan");
    EXPECT_EQ(plan["version"], 1);
    EXPECT_EQ(plan["mission"]["version"], 2);
    for (const char* key : {"cruiseSpeed", "firmwareType", "hoverSpeed", "items",
                            "plannedHomePosition", "vehicleType"})
      EXPECT_TRUE(plan["mission"].contains(key)) << id << " " << key;
    EXPECT_TRUE(plan["geoFence"].contains("version"));
    EXPECT_TRUE(plan["rallyPoints"].contains("version"));
    EXPECT_DOUBLE_EQ(plan["mission"]["cruiseSpeed"].get<double>(),
                     uav["speed_km_s"].get<double>() * 1000.0);
    const auto& items = plan["mission"]["items"];
    ASSERT_GE(items.size(), 2u) << id;
    for (size_t i = 0; i < items.size(); ++i) {
      EXPECT_EQ(items[i]["command"], 16);
      EXPECT_EQ(items[i]["type"], "SimpleItem");
      EXPECT_EQ(items[i]["doJumpId"], int(i + 1));
      EXPECT_EQ(items[i]["params"].size(), 7u);
    }
    // Home is the UAV's own start: the first waypoint, different for every UAV.
    EXPECT_EQ(items[0]["params"][4], plan["mission"]["plannedHomePosition"][0]);
    EXPECT_EQ(items[0]["params"][5], plan["mission"]["plannedHomePosition"][1]);
  }
  EXPECT_NE(readJson(plans / "UAV-1.plan")["mission"]["plannedHomePosition"],
            readJson(plans / "UAV-2.plan")["mission"]["plannedHomePosition"]);
  // A file where the folder should be is refused before anything runs.
  const fs::path file = plans / "UAV-1.plan";
  const auto bad = uavsim("run scenarios/team-popup-loss.json --out " + out.string() +
                          "-2 --export qgc-plan=" + file.string());
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_NE(bad.out.find("a folder"), std::string::npos) << bad.out;
  EXPECT_FALSE(fs::exists(out.string() + "-2"));
  fs::remove_all(out);
  fs::remove_all(plans);
}

}  // namespace
}  // namespace uav

// `uavsim generate`, `campaign` and `report` end to end: seeded files, bad input, a campaign
// killed with SIGKILL resuming without redoing its finished runs, and the report's files.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "cli/run_command.h"
#include "render/golden.h"
#include "render/png_reader.h"

namespace {

namespace fs = std::filesystem;
using uav::test::CommandResult;
using uav::test::runCommand;
using uav::test::slurp;
using uav::test::uavsim;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("uavsim-campaign-cli-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// results.csv with the planning_ms column blanked (wall-clock: differs between runs).
std::string maskedResults(const fs::path& csv) {
  std::istringstream in(slurp(csv));
  std::string line, out;
  int col = -1;
  for (bool header = true; std::getline(in, line); header = false) {
    std::vector<std::string> cells;
    std::stringstream fields(line);
    for (std::string c; std::getline(fields, c, ',');) cells.push_back(c);
    if (header)
      for (size_t i = 0; i < cells.size(); ++i)
        if (cells[i] == "planning_ms") col = int(i);
    if (col >= 0 && size_t(col) < cells.size() && !header) cells[size_t(col)] = "-";
    for (size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + cells[i];
    out += "\n";
  }
  return out;
}

/// 40 quick missions: 4 generated scenarios of a 300 km field x 10 values of k.
fs::path writeCampaign(const fs::path& dir) {
  const fs::path path = dir / "quick.json";
  std::ofstream(path) << R"({"name": "quick",
    "generate": {"family": "clustered", "count": 4, "seed": 12, "size_km": 300, "radars": 8,
                 "sams": 1, "targets": [2, 3], "moves": 1},
    "vary": [{"key": "planner.k", "from": 0.05, "to": 0.95, "count": 10}]})";
  return path;
}

TEST(CampaignCli, GenerateWritesTheSameLoadableFilesForTheSameSeed) {
  const fs::path d = scratch("generate");
  const std::string opts =
      " --count 5 --seed 42 --radars 12 --sams 2 --targets 1,5 --moves 2 --popups 1 --quiet";
  ASSERT_EQ(uavsim("generate uniform --out " + (d / "a").string() + opts).status, 0);
  ASSERT_EQ(uavsim("generate uniform --out " + (d / "b").string() + opts).status, 0);
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(d / "a")) {
    ++files;
    EXPECT_EQ(slurp(e.path()), slurp(d / "b" / e.path().filename())) << e.path();
    const CommandResult v = uavsim("validate " + e.path().string());
    EXPECT_EQ(v.status, 0) << v.out;
  }
  EXPECT_EQ(files, 5u);
  EXPECT_TRUE(fs::exists(d / "a/uniform-s42-00004.json"));
  fs::remove_all(d);
}

TEST(CampaignCli, BadInputExitsTwoNamingTheProblemAndWritesNothing) {
  const fs::path d = scratch("bad");
  std::ofstream(d / "bad.json") << R"({"name": "b", "generate": {"family": "uniform", "count": 2},
    "vary": [{"key": "planner.k", "values": [0.5, 2]}], "keep": {"track": "yes"}})";
  CommandResult r =
      uavsim("campaign " + (d / "bad.json").string() + " --out " + (d / "out").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("bad.json: keep.track: expected"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d / "out"));
  std::ofstream(d / "bad.json") << R"({"name": "b", "generate": {"family": "uniform", "count": 2},
    "vary": [{"key": "planner.k", "values": [0.5, 2]}]})";
  r = uavsim("campaign " + (d / "bad.json").string() + " --out " + (d / "out").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(
      r.out.find("run 000002 (uniform-s1-00000, planner.k = 2): uniform-s1-00000: planner.k:"),
      std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(d / "out"));

  r = uavsim("campaign " + writeCampaign(d).string() + " --out " + (d / "out").string() +
             " --shard 4/4");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("--shard"), std::string::npos) << r.out;
  r = uavsim("report " + d.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("no campaign.json"), std::string::npos) << r.out;
  r = uavsim("generate uniform --out " + (d / "gen").string() +
             " --radars 3000 --kill-radius-km 200,300 --size-km 1000");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("--kill-radius-km"), std::string::npos) << r.out;
  r = uavsim("generate uniform --out " + (d / "gen").string() +
             " --radars 3000 --kill-radius-km 100,200");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("could not place the start"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d / "gen"));
  fs::remove_all(d);
}

TEST(CampaignCli, AKilledCampaignResumesWithoutRedoingFinishedRuns) {
  const fs::path d = scratch("kill");
  const fs::path campaign = writeCampaign(d);
  ASSERT_EQ(uavsim("campaign " + campaign.string() + " --out " + (d / "whole").string() +
                   " --jobs 2 --quiet")
                .status,
            0);
  ASSERT_EQ(uavsim("report --no-plot --quiet " + (d / "whole").string()).status, 0);

  // Killed once some runs are finished, with its two workers.
  const fs::path out = d / "killed";
  const pid_t pid = uav::test::startQuietly(
      {UAVSIM_EXE, "campaign", campaign.string(), "--out", out.string(), "--jobs", "2"});
  auto finished = [&] {
    size_t n = 0;
    if (fs::exists(out / "runs"))
      for (const auto& e : fs::directory_iterator(out / "runs"))
        n += fs::exists(e.path() / "summary.json");
    return n;
  };
  // Up to a minute: the sanitized build runs missions 10-30 times slower.
  for (int i = 0; i < 12000 && finished() < 8; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(pid, SIGKILL);
  int raw = 0;
  waitpid(pid, &raw, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the workers die with it
  const size_t before = finished();
  ASSERT_GE(before, 8u);
  ASSERT_LT(before, 40u) << "the campaign finished before it was killed: nothing to resume";

  // Every summary present is whole; nothing temporary is left.
  std::map<std::string, ino_t> inodes;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    EXPECT_NE(e.path().filename().string().front(), '.') << e.path();
    if (e.path().filename() != "summary.json") continue;
    const auto j = nlohmann::json::parse(slurp(e.path()), nullptr, false);
    ASSERT_FALSE(j.is_discarded()) << e.path();
    EXPECT_TRUE(j.contains("campaign") && j.contains("outcome")) << e.path();
    struct stat st {};
    stat(e.path().c_str(), &st);
    inodes[e.path().string()] = st.st_ino;
  }
  const CommandResult resumed =
      uavsim("campaign " + campaign.string() + " --out " + out.string() + " --jobs 2");
  EXPECT_EQ(resumed.status, 0) << resumed.out;
  EXPECT_NE(resumed.out.find(std::to_string(40 - inodes.size()) + " runs in"), std::string::npos)
      << resumed.out;
  EXPECT_NE(resumed.out.find(std::to_string(inodes.size()) + " done before"), std::string::npos)
      << resumed.out;
  for (const auto& [path, inode] : inodes) {
    struct stat st {};
    stat(path.c_str(), &st);
    EXPECT_EQ(st.st_ino, inode) << path << " was written again";
  }
  ASSERT_EQ(uavsim("report --no-plot --quiet " + out.string()).status, 0);
  EXPECT_EQ(maskedResults(out / "results.csv"), maskedResults(d / "whole/results.csv"));
  fs::remove_all(d);
}

TEST(CampaignCli, SigtermToTheCampaignAloneStopsItsWorkersBetweenStepsAndSaysSo) {
  const fs::path d = scratch("term");
  const fs::path out = d / "out";
  const pid_t pid = uav::test::startQuietly(
      {"/bin/sh", "-c",
       std::string(UAVSIM_EXE) + " campaign " + writeCampaign(d).string() + " --out " +
           out.string() + " --jobs 2 > " + (d / "log").string() + " 2>&1"});
  for (int i = 0; i < 12000 && !fs::exists(out / "runs/000002/summary.json"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  // The shell's child is uavsim: signal it alone (not its process group), as a scheduler may.
  const CommandResult pids = runCommand("pgrep -P " + std::to_string(pid));
  ASSERT_EQ(pids.status, 0) << pids.out;
  kill(std::stoi(pids.out), SIGTERM);
  int raw = 0;
  waitpid(pid, &raw, 0);
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 128 + SIGTERM) << slurp(d / "log");
  EXPECT_NE(slurp(d / "log").find("SIGTERM: stopped;"), std::string::npos) << slurp(d / "log");
  // [c]: the pattern does not match the shell running pgrep.
  EXPECT_EQ(runCommand("pgrep -f '[c]ampaign " + (d / "quick.json").string() + "'").status, 1)
      << "a worker outlived the campaign";
  const CommandResult resumed =
      uavsim("campaign " + (d / "quick.json").string() + " --out " + out.string());
  EXPECT_EQ(resumed.status, 0) << resumed.out;
  EXPECT_NE(resumed.out.find("done before"), std::string::npos) << resumed.out;
  fs::remove_all(d);
}

TEST(CampaignCli, ReportWritesTheTableTheSummaryAndTheFigure) {
  const fs::path d = scratch("report");
  ASSERT_EQ(uavsim("campaign " + writeCampaign(d).string() + " --out " + (d / "out").string() +
                   " --quiet --shard 0/2")
                .status,
            0);
  // Half the runs: the report is written and says what is missing, exit 1.
  CommandResult r = uavsim("report --no-plot " + (d / "out").string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("20 of 40 runs have no summary yet (the first: runs/000001)"),
            std::string::npos)
      << r.out;
  ASSERT_EQ(uavsim("campaign " + (d / "quick.json").string() + " --out " + (d / "out").string() +
                   " --quiet --shard 1/2")
                .status,
            0);
  r = uavsim("report " + (d / "out").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string csv = slurp(d / "out/results.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 41);
  EXPECT_EQ(csv.rfind("run,scenario,source,repetition,param:planner.k,method,k,", 0), 0u)
      << csv.substr(0, 200);
  const std::string md = slurp(d / "out/report.md");
  EXPECT_NE(md.find("40 of 40 runs finished"), std::string::npos) << md;
  const uav::render::Image png =
      uav::render::readPng((d / "out/report.png").string());  // throws naming the file
  EXPECT_GE(png.width, 800);
  EXPECT_GE(png.height, 600);
  fs::remove_all(d);
}

}  // namespace

namespace {

// A campaign over team size: team runs are flown by the team's world, results.csv gains the
// team's columns, report.md a table by team size.
TEST(CampaignCli, ACampaignOverTeamSizeReportsTheTeamsMeasures) {
  const fs::path dir = scratch("team");
  const nlohmann::json scenario =
      nlohmann::json::parse(slurp(fs::current_path() / "scenarios/team-crossing-routes.json"));
  nlohmann::json sizes = nlohmann::json::array();
  for (size_t n = 2; n <= 4; n += 2) {
    nlohmann::json uavs = nlohmann::json::array();
    for (size_t u = 0; u < n; ++u) uavs.push_back(scenario["uavs"][u]);
    sizes.push_back(uavs);
  }
  const nlohmann::json campaign{
      {"name", "team"},
      {"scenarios", {(fs::current_path() / "scenarios/team-crossing-routes.json").string()}},
      {"vary", {{{"key", "uavs"}, {"values", sizes}}}}};
  std::ofstream(dir / "team.json") << campaign.dump(2);
  const CommandResult run =
      uavsim("campaign " + (dir / "team.json").string() + " --out " + (dir / "out").string());
  ASSERT_EQ(run.status, 0) << run.out;
  const CommandResult report = uavsim("report " + (dir / "out").string());
  ASSERT_EQ(report.status, 0) << report.out;
  const std::string csv = slurp(dir / "out" / "results.csv");
  for (const char* column :
       {"uavs", "makespan_s", "team_total_J", "min_separation_km", "arrival_spread_s"})
    EXPECT_NE(csv.substr(0, csv.find('\n')).find(column), std::string::npos) << column;
  const std::string md = slurp(dir / "out" / "report.md");
  EXPECT_NE(md.find("## By team size"), std::string::npos) << md;
  EXPECT_NE(md.find("| 2 | 1 | 100.0 % |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 4 | 1 | 100.0 % |"), std::string::npos) << md;
  // The team's runs keep no figure unless asked; their summaries are the team's.
  const nlohmann::json first = nlohmann::json::parse(slurp(dir / "out/runs/000000/summary.json"));
  EXPECT_EQ(first["team"]["uavs"], 2);
  EXPECT_EQ(first["campaign"]["run"], "000000");
  fs::remove_all(dir);
}

}  // namespace

namespace {

/// Pixels of `png` of exactly the colour #rrggbb.
size_t pixelsOf(const uav::render::Image& png, std::uint32_t rgb) {
  size_t n = 0;
  for (size_t i = 0; i + 2 < png.rgb.size(); i += 3)
    n += png.rgb[i] == (rgb >> 16 & 0xff) && png.rgb[i + 1] == (rgb >> 8 & 0xff) &&
         png.rgb[i + 2] == (rgb & 0xff);
  return n;
}

// The figure of a campaign over team size and allocation has the section by team size
// (scripts/campaign_report.py): success rate, makespan, team J and least separation against the
// number of UAVs, one series per allocation method, in the colours after the method's (blue):
// vermillion (#D55E00) and bluish green (#009E73). Without the team's columns the same runs
// draw neither colour.
TEST(CampaignCli, ATeamSizeCampaignsFigureHasThePanelsByTeamSize) {
  const fs::path dir = scratch("team-figure");
  const fs::path scenarioFile = fs::current_path() / "scenarios/team-crossing-routes.json";
  const nlohmann::json scenario = nlohmann::json::parse(slurp(scenarioFile));
  nlohmann::json sizes = nlohmann::json::array();
  for (size_t n = 2; n <= 4; n += 2) {
    nlohmann::json uavs = nlohmann::json::array();
    for (size_t u = 0; u < n; ++u) uavs.push_back(scenario["uavs"][u]);
    sizes.push_back(uavs);
  }
  const nlohmann::json campaign{{"name", "team-figure"},
                                {"scenarios", {scenarioFile.string()}},
                                {"vary",
                                 {{{"key", "uavs"}, {"values", sizes}},
                                  {{"key", "team.allocation"}, {"values", {"exact", "fast"}}}}}};
  std::ofstream(dir / "team.json") << campaign.dump(2);
  const CommandResult run = uavsim("campaign " + (dir / "team.json").string() + " --out " +
                                   (dir / "out").string() + " --quiet");
  ASSERT_EQ(run.status, 0) << run.out;
  const CommandResult report = uavsim("report " + (dir / "out").string());
  ASSERT_EQ(report.status, 0) << report.out;
  EXPECT_NE(report.out.find("team panels by team size (4 team runs, 2 to 4 UAVs, 2 series): "
                            "(a) success rate vs team size: 4 points; (b) makespan vs team size "
                            "(successful runs): 4 points; (c) team cost vs team size (successful "
                            "runs): 4 points; (d) least separation vs team size (all runs): 4 "
                            "points"),
            std::string::npos)
      << report.out;
  const uav::render::Image png = uav::render::readPng((dir / "out/report.png").string());
  EXPECT_GT(pixelsOf(png, 0xD55E00), 500u) << "the first allocation's series is not drawn";
  EXPECT_GT(pixelsOf(png, 0x009E73), 500u) << "the second allocation's series is not drawn";

  // The same rows without the team's columns (the last eight, numbers without commas).
  std::istringstream in(slurp(dir / "out/results.csv"));
  std::string stripped;
  for (std::string line; std::getline(in, line);) {
    for (int i = 0; i < 8; ++i) line.erase(line.rfind(','));
    stripped += line + "\n";
  }
  std::ofstream(dir / "no-team.csv") << stripped;
  const CommandResult plain =
      runCommand("python3 scripts/campaign_report.py " + (dir / "no-team.csv").string() + " " +
                 (dir / "no-team.png").string());
  ASSERT_EQ(plain.status, 0) << plain.out;
  EXPECT_EQ(plain.out.find("team panels"), std::string::npos) << plain.out;
  const uav::render::Image none = uav::render::readPng((dir / "no-team.png").string());
  EXPECT_EQ(pixelsOf(none, 0xD55E00), 0u);
  EXPECT_EQ(pixelsOf(none, 0x009E73), 0u);
  fs::remove_all(dir);
}

// A one-UAV campaign's figure is the one drawn before the team's panels existed, pixel for
// pixel: tests/golden/report/one-uav-method-k.png was drawn by that script from
// tests/campaign/data/report-one-uav-results.csv (16 runs: 2 generated scenarios x 2 methods x
// 4 values of k), and the script draws the same PNG for the same CSV.
TEST(CampaignCli, AOneUavCampaignsFigureIsUnchangedByTheTeamPanels) {
  const fs::path dir = scratch("one-uav-figure");
  const CommandResult r = runCommand(
      "python3 scripts/campaign_report.py tests/campaign/data/report-one-uav-results.csv " +
      (dir / "report.png").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("(16 runs, 2 methods)"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("team panels"), std::string::npos) << r.out;
  uav::testing::expectMatchesGolden(uav::render::readPng((dir / "report.png").string()),
                                    "report/one-uav-method-k.png", {0, 0.0, 0.0});
  fs::remove_all(dir);
}

}  // namespace

// Running campaigns: the same results on 1 or 2 workers and in shards, resuming without
// redoing finished runs, refusing another campaign's folder, and the report's tables.
#include "campaign/campaign_runner.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "campaign/campaign_report.h"
#include "io/atomic_file.h"

namespace uav::campaign {
namespace {

namespace fs = std::filesystem;

/// A small, quick campaign: 4 generated scenarios of a 300 km field x 3 values of k = 12 runs.
constexpr const char* kCampaign = R"({"name": "quick",
  "generate": {"family": "uniform", "count": 4, "seed": 3, "size_km": 300, "radars": 6, "sams": 1,
               "targets": [1, 2], "moves": 1},
  "vary": [{"key": "planner.k", "values": [0.1, 0.5, 0.9]}],
  "keep": {"figures_first": 1, "track": true}})";

class CampaignRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("uavsim-campaign-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    campaignPath_ = (dir_ / "quick.json").string();
    std::ofstream(campaignPath_) << kCampaign;
  }
  void TearDown() override { fs::remove_all(dir_); }

  CampaignTotals run(
      const std::string& out, int jobs, int shard = 0, int shards = 1,
      std::function<int()> interrupted = [] { return 0; }) {
    const CampaignPlan plan(loadCampaign(campaignPath_));
    CampaignOptions o;
    o.outDir = (dir_ / out).string();
    o.jobs = jobs;
    o.shard = shard;
    o.shards = shards;
    return runCampaign(plan, o, interrupted);
  }
  /// results.csv with the wall-clock column (planning_ms) blanked.
  std::string maskedResults(const std::string& out) {
    ReportTotals totals;
    ResultsTable t = gatherResults((dir_ / out).string(), totals);
    size_t col = 0;
    while (t.header[col] != "planning_ms") ++col;
    for (auto& row : t.rows) row[col] = "masked";
    return t.csv();
  }

  fs::path dir_;
  std::string campaignPath_;
};

TEST_F(CampaignRun, OneWorkerTwoWorkersAndTwoShardsGiveTheSameResults) {
  const CampaignTotals one = run("one", 1);
  EXPECT_EQ(one.runs, 12u);
  EXPECT_EQ(one.done, 12u);
  EXPECT_EQ(one.errors, 0u);
  const CampaignTotals two = run("two", 2);
  EXPECT_EQ(two.done, 12u);
  EXPECT_EQ(run("shards", 1, 0, 2).done, 6u);
  EXPECT_EQ(run("shards", 2, 1, 2).done, 6u);
  const std::string expected = maskedResults("one");
  EXPECT_EQ(std::count(expected.begin(), expected.end(), '\n'), 13);
  EXPECT_EQ(maskedResults("two"), expected);
  EXPECT_EQ(maskedResults("shards"), expected);
  // Kept outputs: figures for the first run only, a track for every run.
  EXPECT_TRUE(fs::exists(dir_ / "one/runs/000000/figure.png"));
  EXPECT_FALSE(fs::exists(dir_ / "one/runs/000001/figure.png"));
  EXPECT_TRUE(fs::exists(dir_ / "two/runs/000011/track.csv"));
}

TEST_F(CampaignRun, ResumingSkipsFinishedRunsAndRedoesMissingOrBrokenOnes) {
  ASSERT_EQ(run("out", 2).done, 12u);
  const fs::path runs = dir_ / "out/runs";
  struct stat before {};
  ASSERT_EQ(::stat((runs / "000005/summary.json").c_str(), &before), 0);
  fs::remove(runs / "000003/summary.json");                          // killed before its summary
  std::ofstream(runs / "000007/summary.json") << "{\"scenario\": ";  // a torn write (not ours)
  const CampaignTotals again = run("out", 2);
  EXPECT_EQ(again.skipped, 10u);
  EXPECT_EQ(again.done, 2u);
  struct stat after {};
  ASSERT_EQ(::stat((runs / "000005/summary.json").c_str(), &after), 0);
  EXPECT_EQ(before.st_ino, after.st_ino) << "a finished run was redone";
  EXPECT_EQ(before.st_mtim.tv_nsec, after.st_mtim.tv_nsec);
  ASSERT_EQ(run("fresh", 1).done, 12u);
  EXPECT_EQ(maskedResults("out"), maskedResults("fresh"));
}

TEST_F(CampaignRun, AnInterruptedRunLeavesNoSummaryAndIsRunLater) {
  // "Interrupted" once three runs are finished: seen by the worker between steps and by the
  // campaign's own process (the file system is what they share).
  const fs::path runs = dir_ / "out/runs";
  auto finished = [&] {
    size_t n = 0;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(runs, ec))
      n += fs::exists(e.path() / "summary.json");
    return n;
  };
  const CampaignTotals t = run("out", 1, 0, 1, [&] { return finished() >= 3 ? SIGINT : 0; });
  EXPECT_EQ(t.interruptedBy, SIGINT);
  EXPECT_EQ(t.done, 3u);
  EXPECT_EQ(finished(), 3u);
  const CampaignTotals rest = run("out", 2);
  EXPECT_EQ(rest.skipped, 3u);
  EXPECT_EQ(rest.done, 9u);
}

TEST_F(CampaignRun, KeepsTheFiguresOfFailedMissionsOnly) {
  // A field of 40 radars of 25-35 km in 300 km walls some targets in (4 of these 6).
  std::ofstream(campaignPath_) << R"({"name": "dense",
    "generate": {"family": "uniform", "count": 6, "seed": 5, "size_km": 300, "radars": 40,
                 "sams": 0, "kill_radius_km": [25, 35], "targets": 1, "moves": 0},
    "keep": {"figures_of_failures": true}})";
  ASSERT_EQ(run("out", 2).done, 6u);
  ReportTotals totals;
  const ResultsTable t = gatherResults((dir_ / "out").string(), totals);
  const size_t outcome =
      size_t(std::find(t.header.begin(), t.header.end(), "outcome") - t.header.begin());
  ASSERT_LT(outcome, t.header.size());
  size_t failures = 0;
  for (const auto& row : t.rows) {
    const bool failed = row[outcome] != "all_targets_hit";
    failures += failed;
    EXPECT_EQ(fs::exists(dir_ / "out/runs" / row[0] / "figure.png"), failed)
        << row[0] << " " << row[outcome];
  }
  EXPECT_GT(failures, 0u);
  EXPECT_LT(failures, 6u);
}

TEST_F(CampaignRun, RefusesAFolderOfAnotherCampaign) {
  ASSERT_EQ(run("out", 1, 0, 4).done, 3u);
  std::ofstream(campaignPath_) << std::string(kCampaign).replace(10, 5, "other");
  EXPECT_THROW(run("out", 1), io::OutputError);
  fs::create_directories(dir_ / "mine/runs");  // a runs/ folder uavsim did not make
  EXPECT_THROW(run("mine", 1), io::OutputError);
}

TEST_F(CampaignRun, TheReportHasARowPerRunAndNamesTheMissingOnes) {
  ASSERT_EQ(run("out", 2, 0, 3).done, 4u);  // runs 0, 3, 6, 9 of 12
  ReportTotals totals;
  const ResultsTable table = gatherResults((dir_ / "out").string(), totals);
  EXPECT_EQ(totals.runs, 12u);
  EXPECT_EQ(totals.present, 4u);
  ASSERT_EQ(totals.missing.size(), 8u);
  EXPECT_EQ(totals.missing.front(), "000001");
  ASSERT_EQ(table.rows.size(), 4u);
  const std::vector<std::string> expected{"run",
                                          "scenario",
                                          "source",
                                          "repetition",
                                          "param:planner.k",
                                          "method",
                                          "k",
                                          "threats",
                                          "radars",
                                          "sams",
                                          "targets",
                                          "outcome",
                                          "success",
                                          "hits",
                                          "length_km",
                                          "cost_fine_J",
                                          "threat_cost",
                                          "min_radar_margin_km",
                                          "replans",
                                          "planning_ms",
                                          "sim_time_s"};
  EXPECT_EQ(table.header, expected);
  const auto& row = table.rows[1];  // run 000003: scenario 3 at k = 0.1 (k varies slowest)
  EXPECT_EQ(row[0], "000003");
  EXPECT_EQ(row[2], "uniform-s3-00003");
  EXPECT_EQ(row[4], "0.1");
  EXPECT_EQ(row[5], "paper");
  EXPECT_EQ(row[6], "0.1");
  EXPECT_EQ(row[7], "7");
  EXPECT_EQ(row[12], row[11] == "all_targets_hit" ? "1" : "0");
  EXPECT_GT(std::stod(row[14]), 0.0);
  const std::string md = reportMarkdown("quick", table, totals);
  EXPECT_NE(md.find("4 of 12 runs finished (8 missing, the first 000001)"), std::string::npos)
      << md;
  EXPECT_NE(md.find("## By planner.k and method"), std::string::npos) << md;
  EXPECT_NE(md.find("| 0.1 | paper | 2 |"), std::string::npos) << md;
}

}  // namespace
}  // namespace uav::campaign

// Runs the real program: what a user types, what it prints, what it leaves behind.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <nlohmann/json.hpp>
#include <vector>

#include "cli/run_command.h"
#include "render/png_reader.h"

namespace {

namespace fs = std::filesystem;

using Result = uav::test::CommandResult;
using uav::test::runCommand;

Result run(const std::string& args) { return runCommand(std::string(UAVSIM_EXE) + " " + args); }

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("uavsim-cli-test-" + name);
  fs::remove_all(d);
  return d;
}

// A copy of the paper scenario with one change, written to a scratch file.
fs::path paperWith(const std::string& name, const std::function<void(nlohmann::json&)>& change) {
  std::ifstream in("scenarios/paper-fig4.json");
  nlohmann::json j = nlohmann::json::parse(in);
  change(j);
  const fs::path p = fs::temp_directory_path() / ("uavsim-cli-test-" + name + ".json");
  std::ofstream(p) << j.dump(2);
  return p;
}

TEST(Cli, ValidateReportsAnUnknownKeyAndABadKWithTheirFields) {
  const fs::path bad = paperWith("bad", [](nlohmann::json& j) {
    j["planner"]["k"] = 2;
    j["uav"]["colour"] = "red";
  });
  const Result r = run("validate " + bad.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find(bad.string() + ": planner.k: 2 is out of range"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find(bad.string() + ": uav.colour: unknown key"), std::string::npos) << r.out;
  EXPECT_EQ(run("validate scenarios/paper-fig4.json").status, 0);
}

TEST(Cli, ManyBadThreatsPrintAHundredLinesAndHowManyMore) {
  const fs::path bad = paperWith("many-bad", [](nlohmann::json& j) {
    for (int i = 0; i < 150; ++i)
      j["threats"]["radars"].push_back({{"id", "B" + std::to_string(i)},
                                        {"position_km", {100 + i, 100}},
                                        {"kill_radius_km", -1}});
  });
  const Result r = run("validate " + bad.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 101) << r.out;
  EXPECT_NE(r.out.find(bad.string() + ": ... and 50 more problems (150 in all; the first 100 are "
                                      "shown)"),
            std::string::npos)
      << r.out;
}

TEST(Cli, AnOutputThatCannotBeWrittenIsBadInputNamingIt) {
  // --out on a file, and under a folder that cannot be made: exit 2, the path named, and the
  // file left as it was.
  const fs::path file = fs::temp_directory_path() / "uavsim-cli-test-out-file";
  std::ofstream(file) << "mine";
  Result r = run("run scenarios/paper-fig4.json --no-figures --out " + file.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(file.string() + ": cannot create the output folder"), std::string::npos)
      << r.out;
  std::ifstream in(file);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "mine");
  r = run("run scenarios/paper-fig4.json --no-figures --out /proc/uavsim-cannot-be-made");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("/proc/uavsim-cannot-be-made: cannot create the output folder"),
            std::string::npos)
      << r.out;
}

TEST(Cli, FilesInTheOutputFolderThatUavsimDidNotWriteAreLeftAlone) {
  const fs::path out = scratch("foreign");
  fs::create_directories(out);
  std::ofstream(out / "notes.txt") << "the user's";
  const Result r = run("run scenarios/k-change.json --no-figures --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream in(out / "notes.txt");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "the user's");
  for (const auto& entry : fs::directory_iterator(out)) {
    const std::string name = entry.path().filename().string();
    EXPECT_TRUE(name == "notes.txt" || name == "summary.json" || name == "track.csv" ||
                name == "plans.json" || name == "scenario.json")
        << "unexpected " << name << " (a temporary file left behind?)";
  }
}

// SIGINT or SIGTERM during a long run: it stops after the step, writes whole outputs (the
// summary says `interrupted`, the video is closed and playable) and exits 128 + the signal.
TEST(Cli, ASignalStopsALongRunWithWholeOutputs) {
  for (const int signal : {SIGINT, SIGTERM}) {
    const fs::path out = scratch("signal-" + std::to_string(signal));
    const std::string video = (out / "mission.mp4").string();
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      std::freopen("/dev/null", "w", stdout);
      std::freopen("/dev/null", "w", stderr);
      execl(UAVSIM_EXE, UAVSIM_EXE, "run", "scenarios/paper-fig4.json", "--out",
            out.string().c_str(), "--video", video.c_str(), "--frame-every", "1", "--size",
            "320x240", static_cast<char*>(nullptr));
      _exit(127);
    }
    // Until the video has frames in it, then the signal.
    for (int i = 0; i < 600 && !(fs::exists(video) && fs::file_size(video) > 0); ++i) usleep(50000);
    usleep(500000);
    kill(pid, signal);
    int raw = 0;
    waitpid(pid, &raw, 0);
    ASSERT_TRUE(WIFEXITED(raw));
    EXPECT_EQ(WEXITSTATUS(raw), 128 + signal);
    std::ifstream in(out / "summary.json");
    const nlohmann::json summary = nlohmann::json::parse(in);
    EXPECT_EQ(summary["outcome"], "interrupted");
    EXPECT_LT(summary["sim_time_s"].get<double>(), 30000.0) << "it stopped early";
    const Result probe = runCommand("ffprobe -v error -show_entries format=duration -of csv=p=0 " +
                                 video);
    EXPECT_EQ(probe.status, 0) << probe.out;
    EXPECT_GT(std::atof(probe.out.c_str()), 0.0) << probe.out;
  }
}

TEST(Cli, PlanJsonHasTheFieldsAndASafePlanFromStartToTarget) {
  const Result r = run("plan scenarios/paper-fig4.json --json --roadmap");
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("status"), "found");
  for (const char* key : {"fuel", "radar", "sam", "total"})
    EXPECT_TRUE(j.at("cost").contains(key)) << key;
  EXPECT_GT(j.at("length_km").get<double>(), 0.0);
  EXPECT_EQ(j.at("path").front(), j.at("start_km"));
  EXPECT_EQ(j.at("path").back(), j.at("goal_km"));
  EXPECT_EQ(j.at("goal_km"), nlohmann::json::array({1650.0, 1950.0}));
  EXPECT_GT(j.at("min_radar_margin_km").get<double>(), 0.0);
  EXPECT_GT(j.at("voronoi").at("vertices").size(), 10u);
  EXPECT_GT(j.at("voronoi").at("edges").size(), 10u);
  EXPECT_GE(j.at("planning_ms").get<double>(), 0.0);
}

TEST(Cli, BadOptionsExitTwoAndWriteNothing) {
  const fs::path out = scratch("bad-options");
  const std::vector<std::string> cases = {
      "run scenarios/paper-fig4.json --out " + out.string() + " --size 10x",
      "run scenarios/paper-fig4.json --out " + out.string() + " --hide clouds",
      "run scenarios/paper-fig4.json --out " + out.string() + " --video x.avi",
      "run scenarios/missing.json --out " + out.string(),
      "plan scenarios/paper-fig4.json --k 2",
      "plan scenarios/paper-fig4.json --target 4",
      "frobnicate"};
  for (const std::string& args : cases) {
    const Result r = run(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.out;
    EXPECT_FALSE(r.out.empty()) << args;
    EXPECT_FALSE(fs::exists(out)) << args << " left " << out;
  }
}

TEST(Cli, RunWritesTheRecordAndTheFigures) {
  const fs::path out = scratch("run") / "nested";
  const Result r = run("run scenarios/k-change.json --out " + out.string() + " --size 320x240");
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* f : {"summary.json", "track.csv", "figure.png", "leg-1.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const auto img = uav::render::readPng((out / "figure.png").string());
  ASSERT_TRUE(img);
  EXPECT_EQ(img->width, 320);
  EXPECT_EQ(img->height, 240);
  std::ifstream in(out / "summary.json");
  EXPECT_EQ(nlohmann::json::parse(in).at("outcome"), "all_targets_hit");
  fs::remove_all(out.parent_path());
}

TEST(Cli, RenderWritesOneFrameAtTheRequestedTime) {
  const fs::path png = scratch("render.png");
  const Result r =
      run("render scenarios/paper-fig4.json --at 3000 --size 400x300 --out " + png.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("at t = 3000 s"), std::string::npos) << r.out;
  const auto img = uav::render::readPng(png.string());
  ASSERT_TRUE(img);
  EXPECT_EQ(img->width, 400);
  EXPECT_EQ(img->height, 300);
  fs::remove(png);
}

TEST(Cli, SweepShowsLengthRisingAndThreatFallingWithK) {
  const Result r = run("sweep scenarios/paper-fig4.json --steps 6 --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json plans = nlohmann::json::parse(r.out).at("plans");
  ASSERT_EQ(plans.size(), 6u);
  for (size_t i = 1; i < plans.size(); ++i) {
    EXPECT_GE(plans[i].at("length_km").get<double>(),
              plans[i - 1].at("length_km").get<double>() * (1 - 1e-9));
    EXPECT_LE(plans[i].at("cost").at("threat").get<double>(),
              plans[i - 1].at("cost").at("threat").get<double>() * (1 + 1e-9));
  }
  EXPECT_DOUBLE_EQ(plans.back().at("k").get<double>(), 1.0);
  EXPECT_GT(plans.back().at("length_km").get<double>(),
            plans.front().at("length_km").get<double>());
}

TEST(Cli, NoSafePathExitsOne) {
  const Result r = run("run tests/sim/data/walled-target.json --out " + scratch("walled").string() +
                       " --no-figures");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("no_safe_path"), std::string::npos) << r.out;
}

// Every method answers `plan --json` on every scenario, with the one yardstick (cost_fine) beside
// its own cost; the refined method's own cost is that yardstick to 0.1 %.
TEST(Cli, EveryMethodPlansEveryScenarioAndReportsTheFineCost) {
  for (const auto& entry : fs::directory_iterator("scenarios")) {
    const std::string file = entry.path().string();
    for (const char* method : {"paper", "refined", "grid", "rrtstar"}) {
      const Result r = run("plan " + file + " --json --method " + method);
      ASSERT_EQ(r.status, 0) << file << " " << method << ": " << r.out;
      const nlohmann::json j = nlohmann::json::parse(r.out);
      EXPECT_EQ(j["method"], method);
      EXPECT_EQ(j["status"], "found");
      ASSERT_TRUE(j.contains("cost_fine")) << file << " " << method;
      const double fine = j["cost_fine"]["total"], own = j["cost"]["total"];
      EXPECT_GT(fine, 0.0);
      double partsFine = 0.0;
      for (const auto& part : j["parts"]) partsFine += part["cost_fine"]["total"].get<double>();
      EXPECT_NEAR(partsFine, fine, 1e-9 * fine) << "the parts' fine costs sum to the plan's";
      if (std::string(method) == "refined") {
        EXPECT_NEAR(own, fine, 1e-3 * fine) << file;
      }
    }
  }
}

TEST(Cli, TheRefinedMethodIsCheaperThanThePaperOnTheYardstick) {
  for (int target = 1; target <= 3; ++target) {
    double fine[2];
    int i = 0;
    for (const char* method : {"paper", "refined"}) {
      const Result r = run("plan scenarios/paper-fig4.json --json --target " +
                           std::to_string(target) + " --method " + method);
      ASSERT_EQ(r.status, 0) << r.out;
      fine[i++] = nlohmann::json::parse(r.out)["cost_fine"]["total"];
    }
    EXPECT_LT(fine[1], 0.97 * fine[0]) << "target " << target;
  }
}

TEST(Cli, MethodOptionAndKeysAreCheckedWithTheirNames) {
  const Result bad = run("plan scenarios/paper-fig4.json --method rrt");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find("--method: rrt not in {paper,refined,grid,rrtstar}"), std::string::npos)
      << bad.out;
  for (const char* cmd : {"run", "render", "sweep", "view"})
    EXPECT_EQ(run(std::string(cmd) + " scenarios/paper-fig4.json --method nope --out /tmp/x").status, 2)
        << cmd;
  const fs::path file = paperWith("methods", [](nlohmann::json& j) {
    j["planner"]["method"] = "astar";
    j["planner"]["grid"] = {{"cell_km", 0.001}};
    j["planner"]["rrtstar"] = {{"iterations", 0}};
  });
  const Result r = run("validate " + file.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("planner.method: \"astar\" is not allowed, expected one of \"paper\", "
                       "\"refined\", \"grid\", \"rrtstar\""),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("planner.grid.cell_km: 0.001 km cuts the battlefield into"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("planner.rrtstar.iterations: 0 is out of range"), std::string::npos) << r.out;
}

// The world flies a refined plan as it flies a paper plan; the summary names the method and
// gives the flown track on the yardstick; two runs give the same summary.
TEST(Cli, ARefinedMissionIsFlownRecordedAndRepeatable) {
  const fs::path a = scratch("refined-a"), b = scratch("refined-b");
  for (const fs::path& d : {a, b}) {
    const Result r = run("run scenarios/paper-fig4.json --method refined --no-figures --quiet --out " +
                         d.string());
    ASSERT_EQ(r.status, 0) << r.out;
  }
  auto load = [](const fs::path& d) {
    std::ifstream in(d / "summary.json");
    nlohmann::json j = nlohmann::json::parse(in);
    j.erase("phase_ms");
    for (auto& r : j["replans"]) r.erase("planning_ms");
    return j;
  };
  const nlohmann::json s = load(a);
  EXPECT_EQ(s["method"], "refined");
  EXPECT_EQ(s["outcome"], "all_targets_hit");
  EXPECT_GT(s["track"]["min_radar_margin_km"].get<double>(), 0.0);
  EXPECT_LE(s["track"]["max_turn_deg_per_km"].get<double>(), 60.0 + 1e-9);
  EXPECT_NEAR(s["track"]["cost_fine"]["fuel"].get<double>(), s["track"]["length_km"].get<double>(), 1e-6);
  for (const auto& r : s["replans"]) {
    EXPECT_EQ(r["method"], "refined");
    EXPECT_TRUE(r.contains("cost_fine"));
  }
  EXPECT_EQ(s, load(b));
  std::ifstream ta(a / "track.csv"), tb(b / "track.csv");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(ta), {}),
            std::string(std::istreambuf_iterator<char>(tb), {}));
}

// `compare` on every scenario: both files, every method's numbers, the refined method's J_fine
// the least; without timings the figure is the same byte for byte on every run.
TEST(Cli, CompareWritesTheFigureAndTheNumbersForEveryScenario) {
  for (const auto& entry : fs::directory_iterator("scenarios")) {
    const fs::path out = scratch("compare-" + entry.path().stem().string());
    const Result r = run("compare " + entry.path().string() + " --out " + out.string() +
                         " --no-timings --size 480x480");
    ASSERT_EQ(r.status, 0) << r.out;
    ASSERT_TRUE(fs::exists(out / "compare.png"));
    std::ifstream in(out / "compare.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    ASSERT_EQ(j["plans"].size(), 4u);
    double refined = 0.0, least = INFINITY;
    for (const auto& p : j["plans"]) {
      ASSERT_EQ(p["status"], "found") << entry.path() << " " << p["method"];
      const double fine = p["cost_fine"]["total"];
      least = std::min(least, fine);
      if (p["method"] == "refined") refined = fine;
      EXPECT_GE(p["planning_ms"].get<double>(), 0.0);
    }
    EXPECT_EQ(j["best_method"], "refined") << entry.path();
    EXPECT_DOUBLE_EQ(refined, least);
    const auto png = uav::render::readPng((out / "compare.png").string());
    ASSERT_TRUE(png);
    EXPECT_EQ(png->width, 480);
    EXPECT_EQ(png->height, 480);
  }
  const fs::path a = scratch("compare-a"), b = scratch("compare-b");
  for (const fs::path& d : {a, b})
    ASSERT_EQ(run("compare scenarios/paper-fig4.json --methods refined,paper --no-timings --out " +
                  d.string()).status, 0);
  std::ifstream pa(a / "compare.png", std::ios::binary), pb(b / "compare.png", std::ios::binary);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(pa), {}),
            std::string(std::istreambuf_iterator<char>(pb), {}));
}

TEST(Cli, CompareRefusesBadMethodsAndWritesNothing) {
  for (const char* methods : {"refined,astar", "paper,paper", ""}) {
    const fs::path out = scratch("compare-bad");
    const Result r = run("compare scenarios/paper-fig4.json --out " + out.string() +
                         " --methods '" + methods + "'");
    EXPECT_EQ(r.status, 2) << methods << ": " << r.out;
    EXPECT_NE(r.out.find("--methods"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(out)) << "nothing is written on bad input";
  }
  EXPECT_EQ(run("compare scenarios/paper-fig4.json --out /tmp/uavsim-x --target 9").status, 2);
}

}  // namespace

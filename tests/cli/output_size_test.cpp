// Output proportionate to the question: `plan --json` without the Voronoi roadmap unless
// --roadmap asks for it, plans.json written plan by plan (with --no-roadmap to leave the final
// roadmap out), and the peak memory of both on large inputs, measured on the child process.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/run_command.h"
#include "sanitized.h"
#include "scale_scenario.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using uav::test::runCommand;

uav::test::CommandResult run(const std::string& args) {
  return runCommand(std::string(UAVSIM_EXE) + " " + args);
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("uavsim-output-size-test-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Every field but the measured times ("_ms"), which differ between two runs.
json withoutTimings(json j) {
  for (auto it = j.begin(); it != j.end();) {
    const std::string& k = it.key();
    it = k.size() > 3 && k.compare(k.size() - 3, 3, "_ms") == 0 ? j.erase(it) : std::next(it);
  }
  return j;
}

struct Measured {
  int status = -1;    ///< exit status, -1 when killed
  long maxRssMb = 0;  ///< the child's peak resident set
};

long selfPeakMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024;
}

// Runs uavsim with `args`, stdout into `out` and stderr into `out` + ".err", and measures that
// one child's peak memory (wait4). A forked child's resident set until exec (its parent's)
// counts in its peak, so the test process must stay small: it is checked here.
Measured runMeasured(const std::vector<std::string>& args, const fs::path& out) {
  EXPECT_LT(selfPeakMb(), 64) << "the test process's own peak, MB: it would count in the child's";
  const pid_t pid = fork();
  if (pid == 0) {
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open((out.string() + ".err").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (o < 0 || e < 0 || dup2(o, 1) < 0 || dup2(e, 2) < 0) _exit(126);
    std::vector<char*> argv{const_cast<char*>(UAVSIM_EXE)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int raw = 0;
  rusage usage{};
  Measured m;
  if (pid < 0 || wait4(pid, &raw, 0, &usage) != pid) return m;
  m.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  m.maxRssMb = usage.ru_maxrss / 1024;  // kB on Linux
  return m;
}

// bench_scale's seeded field of `radars` radars as a mission file, made in a child process so
// that the test process stays small (see runMeasured).
fs::path scaleScenario(int radars, const fs::path& dir) {
  const fs::path path = dir / ("scale-" + std::to_string(radars) + ".json");
  const pid_t pid = fork();
  if (pid == 0) {
    std::ofstream(path) << uav::bench::scaleScenarioJson(radars, false).dump() << "\n";
    _exit(0);
  }
  int raw = 0;
  waitpid(pid, &raw, 0);
  return path;
}

TEST(OutputSize, PlanJsonLeavesTheRoadmapOutUnlessAskedFor) {
  const auto plain = run("plan scenarios/paper-fig4.json --json");
  ASSERT_EQ(plain.status, 0) << plain.out;
  const json j = json::parse(plain.out);
  EXPECT_FALSE(j.contains("voronoi")) << "the roadmap is not part of the answer by default";
  EXPECT_EQ(j.at("status"), "found");

  const auto with = run("plan scenarios/paper-fig4.json --json --roadmap");
  ASSERT_EQ(with.status, 0) << with.out;
  json w = json::parse(with.out);
  EXPECT_GT(w.at("voronoi").at("vertices").size(), 10u);
  EXPECT_GT(w.at("voronoi").at("edges").size(), 10u);
  EXPECT_EQ(w.at("voronoi").at("edges").at(0).size(), 5u) << "a, b, generators, lethal, cost";
  w.erase("voronoi");
  EXPECT_EQ(withoutTimings(w), withoutTimings(j)) << "--roadmap adds the roadmap, nothing else";

  const auto alone = run("plan scenarios/paper-fig4.json --roadmap");
  EXPECT_EQ(alone.status, 2) << alone.out;
  EXPECT_NE(alone.out.find("--roadmap requires --json"), std::string::npos) << alone.out;
}

// At 100,000 radars the roadmap is 375,000 edges: printed whole it took `plan --json` to 964 MB
// (236 MB without --json). The plan alone keeps it within the plan's own memory. That memory
// was 270 MB; since the threat sums and the Voronoi diagram are built side by side (a third of
// the build's time at this size; docs/performance.md) their buffers are held at the same time:
// 332 MB measured. The bound moved from 300 to 400 MB for that, still far below a roadmap
// printed whole, and within the 500 MB wanted of a whole run.
TEST(OutputSize, PlanJsonAtAHundredThousandRadarsPeaksUnder400MB) {
  if (kSanitizedBuild) GTEST_SKIP() << "a measure of the Release build's memory";
  const fs::path dir = scratch("plan-100000");
  const fs::path scenario = scaleScenario(100000, dir);
  const Measured m = runMeasured({"plan", scenario.string(), "--json"}, dir / "plan.json");
  EXPECT_EQ(m.status, 0) << readAll(dir / "plan.json.err");
  EXPECT_LT(m.maxRssMb, 400) << "peak resident set of uavsim plan --json, MB";
  EXPECT_LT(fs::file_size(dir / "plan.json"), 1u << 20) << "the plan, not the roadmap";
  EXPECT_EQ(json::parse(readAll(dir / "plan.json")).at("status"), "found");
  fs::remove_all(dir);
}

// 500 set_k events, a replan each: plans.json (31 MB) was built as one document and the run
// peaked at 308 MB (5,000 events: 116 MB, 776 MB; docs/performance.md). Written plan by plan,
// the run's memory is its record's: 95 MB measured.
TEST(OutputSize, RunWithFiveHundredReplansPeaksUnder150MB) {
  if (kSanitizedBuild) GTEST_SKIP() << "a measure of the Release build's memory";
  const fs::path dir = scratch("events-500");
  std::ifstream in("scenarios/paper-fig4.json");
  json sc = json::parse(in);
  for (int i = 0; i < 500; ++i)
    sc["events"].push_back({{"at_s", 4.0 * i + 2.0}, {"type", "set_k"}, {"k", i % 2 ? 0.3 : 0.7}});
  std::ofstream(dir / "events.json") << sc.dump();
  const Measured m = runMeasured(
      {"run", (dir / "events.json").string(), "--out", (dir / "out").string(), "--no-figures"},
      dir / "run.txt");
  EXPECT_EQ(m.status, 0) << readAll(dir / "run.txt.err");
  EXPECT_LT(m.maxRssMb, 150) << "peak resident set of uavsim run, MB";
  const json summary = json::parse(readAll(dir / "out/summary.json"));
  EXPECT_GE(summary.at("replans").size(), 500u);
  const std::string plans = readAll(dir / "out/plans.json");
  EXPECT_EQ(plans.substr(0, 17), "{\"final_roadmap\":");
  EXPECT_EQ(plans.substr(plans.size() - 2), "}\n") << "whole";
  fs::remove_all(dir);
}

TEST(OutputSize, RunNoRoadmapWritesPlansJsonWithoutTheFinalRoadmap) {
  const fs::path dir = scratch("no-roadmap");
  const auto a =
      run("run scenarios/k-change.json --quiet --no-figures --out " + (dir / "a").string());
  ASSERT_EQ(a.status, 0) << a.out;
  const auto b = run("run scenarios/k-change.json --quiet --no-figures --no-roadmap --out " +
                     (dir / "b").string());
  ASSERT_EQ(b.status, 0) << b.out;
  json with = json::parse(readAll(dir / "a/plans.json"));
  const json without = json::parse(readAll(dir / "b/plans.json"));
  EXPECT_TRUE(with.contains("final_roadmap"));
  EXPECT_FALSE(without.contains("final_roadmap"));
  with.erase("final_roadmap");
  EXPECT_EQ(with, without) << "--no-roadmap leaves out the final roadmap, nothing else";
  fs::remove_all(dir);
}

TEST(OutputSize, ScenarioWithMoreThanTenThousandEventsExitsTwoAndWritesNothing) {
  const fs::path dir = scratch("events-10001");
  std::ifstream in("scenarios/paper-fig4.json");
  json sc = json::parse(in);
  for (int i = 0; i < 10001; ++i)
    sc["events"].push_back({{"at_s", 4.0 * i}, {"type", "set_k"}, {"k", 0.5}});
  const fs::path file = dir / "many-events.json";
  std::ofstream(file) << sc.dump();
  const auto r = run("run " + file.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(
      r.out.find(file.string() + ": events: 10001 events, more than the 10000 a scenario may hold"),
      std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

}  // namespace

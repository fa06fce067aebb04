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

Result run(const std::string& args) {
  return runCommand(std::string(UAVSIM_EXE) + " " + args);
}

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
    const Result probe =
        runCommand("ffprobe -v error -show_entries format=duration -of csv=p=0 " + video);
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

// Every numeric and path option of every subcommand, given a value its rule refuses: exit 2, a
// message naming the option and what it takes (never CLI11's DBL_MAX), and nothing written.
TEST(Cli, EveryBadOptionValueIsRefusedNamingTheOptionAndWhatItTakes) {
  const fs::path d = scratch("option-values");
  fs::create_directories(d);
  const std::string paper = "scenarios/paper-fig4.json";
  const std::string out = (d / "out").string(), png = (d / "x.png").string();
  const std::string run = "run " + paper + " --no-figures --out " + out;
  const std::string gen = "generate uniform --out " + out;
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      // plan
      {"plan " + paper + " --k nan", "uavsim: --k must be a number from 0 to 1, got nan"},
      {"plan " + paper + " --k inf", "--k must be a number from 0 to 1, got inf"},
      {"plan " + paper + " --k -inf", "--k must be a number from 0 to 1, got -inf"},
      {"plan " + paper + " --k 2", "--k must be a number from 0 to 1, got 2"},
      {"plan " + paper + " --k 0.5x", "--k must be a number from 0 to 1, got \"0.5x\""},
      {"plan " + paper + " --k ''", "--k must be a number from 0 to 1, got an empty value"},
      {"plan " + paper + " --target 0",
       "uavsim: --target must be a target number from 1 to 3 (the scenario has 3 targets), got 0"},
      {"plan " + paper + " --target 4",
       "--target must be a target number from 1 to 3 (the scenario has 3 targets), got 4"},
      {"plan " + paper + " --target 1.5", "--target must be a target number from 1 to 3"},
      {"plan " + paper + " --target nan", "--target must be a target number from 1 to 3"},
      {"plan ''", "uavsim: SCENARIO must name a file, got an empty path"},
      // sweep
      {"sweep " + paper + " --steps 1", "--steps must be a whole number from 2 to 1001, got 1"},
      {"sweep " + paper + " --steps 2.5", "--steps must be a whole number from 2 to 1001, got 2.5"},
      {"sweep " + paper + " --target 0", "--target must be a target number from 1 to 3"},
      // compare
      {"compare " + paper + " --out " + out + " --k nan",
       "--k must be a number from 0 to 1, got nan"},
      {"compare " + paper + " --out " + out + " --target 9",
       "--target must be a target number from 1 to 3 (the scenario has 3 targets), got 9"},
      {"compare " + paper + " --out ''", "--out must name a folder, got an empty path"},
      {"compare " + paper + " --out " + out + " --size 10x",
       "--size must be WxH in pixels, each side a whole number from 16 to 8192 (e.g. 1024x768), "
       "got \"10x\""},
      // run
      {run + " --frame-every 0", "uavsim: --frame-every must be a whole number >= 1, got 0"},
      {run + " --frame-every 2.5", "--frame-every must be a whole number >= 1, got 2.5"},
      {run + " --frame-every nan", "--frame-every must be a whole number >= 1, got nan"},
      {run + " --frame-every 3000000000",
       "--frame-every must be a whole number >= 1, got 3000000000 (at most 2147483647)"},
      {run + " --frame-interval 0", "--frame-interval must be a time in seconds > 0, got 0"},
      {run + " --frame-interval inf", "--frame-interval must be a time in seconds > 0, got inf"},
      {run + " --fps 0", "--fps must be a whole number from 1 to 240, got 0"},
      {run + " --fps 241", "--fps must be a whole number from 1 to 240, got 241"},
      {run + " --size 100000x100",
       "--size must be WxH in pixels, each side a whole number from "
       "16 to 8192 (e.g. 1024x768), got \"100000x100\""},
      {run + " --size 640x480x2", "--size must be WxH in pixels"},
      {run + " --video ''", "--video must name a file, got an empty path"},
      {run + " --altitude-m -1",
       "--altitude-m must be a height in metres from 0 to 100000, got -1"},
      {run + " --tolerance-m 0",
       "--tolerance-m must be a distance in metres from 0.01 to 1000000, got 0"},
      {run + " --tolerance-m nan",
       "--tolerance-m must be a distance in metres from 0.01 to 1000000, got nan"},
      {"run " + paper + " --out ''", "--out must name a folder, got an empty path"},
      {"run '' --out " + out, "SCENARIO must name a file, got an empty path"},
      // render
      {"render " + paper + " --out " + png + " --at nan",
       "uavsim: --at must be a time in seconds >= 0, got nan"},
      {"render " + paper + " --out " + png + " --at -5",
       "--at must be a time in seconds >= 0, got -5"},
      {"render " + paper + " --out " + png + " --at 1e999",
       "--at must be a time in seconds >= 0, got 1e999"},
      {"render " + paper + " --out ''", "uavsim: --out must name a file, got an empty path"},
      // view (refused before any window is opened)
      {"view " + paper + " --speed 5",
       "--speed must be a speed in simulated seconds per second from 10 to 5000, got 5"},
      {"view " + paper + " --speed nan", "--speed must be a speed in simulated seconds per second"},
      {"view " + paper + " --play-to -1", "--play-to must be a time in seconds >= 0, got -1"},
      {"view " + paper + " --frames 0", "--frames must be a whole number >= 1, got 0"},
      {"view " + paper + " --max-fps 0",
       "--max-fps must be a rate in frames per second from 1 to 1000, got 0"},
      {"view " + paper + " --screenshot ''", "--screenshot must name a file, got an empty path"},
      {"view " + paper + " --save-dir ''", "--save-dir must name a folder, got an empty path"},
      // generate: the family's reader, in the scenario loader's words
      {gen + " --count 0",
       "uavsim: --count: 0 is out of range, expected an integer in [1, 1000000]"},
      {gen + " --count -1",
       "uavsim: --count: -1 is out of range, expected an integer in [1, 1000000]"},
      {gen + " --count 1.5",
       "uavsim: --count: 1.5 is not an integer, expected an integer in [1, 1000000]"},
      {gen + " --seed -1",
       "uavsim: --seed: -1 is out of range, expected an integer in [0, 9007199254740991]"},
      {gen + " --seed 1.5",
       "uavsim: --seed: 1.5 is not an integer, expected an integer in [0, "
       "9007199254740991]"},
      {gen + " --seed 18446744073709551615",
       "--seed: 18446744073709551615 is out of range, expected an integer in [0, "
       "9007199254740991]"},
      {gen + " --popups 101",
       "uavsim: --popups: 101 is out of range, expected an integer in [0, 100]"},
      {gen + " --radars abc",
       "uavsim: --radars: expected an integer in [0, 100000], got a string (\"abc\")"},
      {gen + " --size-km nan",
       "uavsim: --size-km: nan is not a finite number, expected a number in [1, 1000000]"},
      {gen + " --targets 0,3",
       "uavsim: --targets[0]: 0 is out of range, expected an integer in [1, 5]"},
      {gen + " --targets 3,1", "uavsim: --targets: expected 1 <= MIN <= MAX <= 5, got (3, 1)"},
      {gen + " --kill-radius-km 0",
       "uavsim: --kill-radius-km: 0 is out of range, expected a number > 0"},
      {gen + " --kill-radius-km 200,300",
       "uavsim: --kill-radius-km: expected 0 < MIN <= MAX <= a quarter of --size-km, got (200, "
       "300)"},
      {gen + " --method astar", "uavsim: --method: \"astar\" is not allowed, expected one of"},
      {"generate Clustered --out " + out,
       "uavsim: FAMILY: \"Clustered\" is not allowed, expected one of \"uniform\", \"clustered\" "
       "(did you mean \"clustered\"?)"},
      {"generate uniform --out ''", "--out must name a folder, got an empty path"},
      // campaign, report
      {"campaign campaigns/k-method-density.json --out " + out + " --jobs 0",
       "uavsim: --jobs must be a whole number from 1 to 256, got 0"},
      {"campaign campaigns/k-method-density.json --out " + out + " --jobs nan",
       "--jobs must be a whole number from 1 to 256, got nan"},
      {"campaign campaigns/k-method-density.json --out " + out + " --shard 4/4",
       "uavsim: --shard must be I/N, whole numbers with 0 <= I < N (e.g. 0/4 .. 3/4), got \"4/4\""},
      {"campaign campaigns/k-method-density.json --out " + out + " --shard -1/4",
       "--shard must be I/N, whole numbers with 0 <= I < N (e.g. 0/4 .. 3/4), got \"-1/4\""},
      {"campaign campaigns/k-method-density.json --out " + out + " --shard 1.5/4",
       "--shard must be I/N"},
      {"campaign campaigns/k-method-density.json --out ''", "--out must name a folder"},
      {"campaign '' --out " + out, "CAMPAIGN must name a file, got an empty path"},
      {"report ''", "DIR must name a folder, got an empty path"},
      // export, import-threats
      {"export " + out + " --format geojson --out ''", "--out must name a file, got an empty path"},
      {"export '' --format geojson --out " + png, "RUNDIR must name a folder, got an empty path"},
      {"export " + out + " --format qgc-plan --out " + png + " --tolerance-m 0",
       "--tolerance-m must be a distance in metres from 0.01 to 1000000, got 0"},
      {"import-threats missing.geojson --origin nan,20 --out " + png,
       "--origin: \"nan,20\" is not LAT,LON in degrees"},
      {"import-threats '' --origin 0,0", "FILE must name a file, got an empty path"},
      {"import-threats x.geojson --origin 0,0 --out ''", "--out must name a file"},
      // validate
      {"validate ''", "SCENARIO must name a file, got an empty path"},
  };
  for (const Case& c : cases) {
    const Result r = ::run(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.out;
    EXPECT_NE(r.out.find(c.message), std::string::npos) << c.args << "\n" << r.out;
    EXPECT_EQ(r.out.find("179769313486"), std::string::npos) << "DBL_MAX in: " << r.out;
    EXPECT_TRUE(fs::is_empty(d)) << c.args << " wrote into " << d;
  }
  fs::remove_all(d);
}

// A good value of each kind still goes through: a leading '+', an exponent, the bounds.
TEST(Cli, GoodOptionValuesAtTheirBoundsAreTaken) {
  const fs::path png = scratch("bounds.png");
  Result r = run("plan scenarios/paper-fig4.json --k 1 --target 3 --json");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(nlohmann::json::parse(r.out)["k"], 1.0);
  r = run("plan scenarios/paper-fig4.json --k 0 --target +1 --json");
  EXPECT_EQ(r.status, 0) << r.out;
  r = run("render scenarios/paper-fig4.json --at 3e3 --size 16x16 --out " + png.string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("at t = 3000 s"), std::string::npos) << r.out;
  fs::remove(png);
  r = run("sweep scenarios/paper-fig4.json --steps 2 --json");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(nlohmann::json::parse(r.out)["plans"].size(), 2u);
}

// A campaign's varied generate.* value and the same value given to `uavsim generate` are refused
// by the one reader, in the same words; only the key's name differs.
TEST(Cli, ACampaignRefusesAVariedFamilyValueInTheWordsOfGenerate) {
  const fs::path d = scratch("family-values");
  fs::create_directories(d);
  std::ofstream(d / "c.json") << R"({"name": "f", "generate": {"family": "uniform", "count": 2},
    "vary": [{"key": "generate.family", "values": ["uniform", "Clustered"]},
             {"key": "generate.seed", "values": [-1]}]})";
  const Result campaign =
      run("campaign " + (d / "c.json").string() + " --out " + (d / "out").string());
  const Result generate = run("generate Clustered --seed -1 --out " + (d / "gen").string());
  EXPECT_EQ(campaign.status, 2) << campaign.out;
  EXPECT_EQ(generate.status, 2) << generate.out;
  const std::string family =
      ": \"Clustered\" is not allowed, expected one of \"uniform\", "
      "\"clustered\" (did you mean \"clustered\"?)";
  const std::string seed = ": -1 is out of range, expected an integer in [0, 9007199254740991]";
  EXPECT_NE(generate.out.find("uavsim: FAMILY" + family), std::string::npos) << generate.out;
  EXPECT_NE(generate.out.find("uavsim: --seed" + seed), std::string::npos) << generate.out;
  EXPECT_NE(
      campaign.out.find("c.json: generate.family" + family +
                        " (in the runs with generate.family = \"Clustered\", generate.seed = -1)"),
      std::string::npos)
      << campaign.out;
  EXPECT_NE(
      campaign.out.find("c.json: generate.seed" + seed +
                        " (in the runs with generate.family = \"uniform\", generate.seed = -1)"),
      std::string::npos)
      << campaign.out;
  EXPECT_FALSE(fs::exists(d / "out"));
  EXPECT_FALSE(fs::exists(d / "gen"));
  fs::remove_all(d);
}

TEST(Cli, RunWritesTheRecordAndTheFigures) {
  const fs::path out = scratch("run") / "nested";
  const Result r = run("run scenarios/k-change.json --out " + out.string() + " --size 320x240");
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* f : {"summary.json", "track.csv", "figure.png", "leg-1.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const uav::render::Image img =
      uav::render::readPng((out / "figure.png").string());  // throws naming the file
  EXPECT_EQ(img.width, 320);
  EXPECT_EQ(img.height, 240);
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
  const uav::render::Image img = uav::render::readPng(png.string());  // throws naming the file
  EXPECT_EQ(img.width, 400);
  EXPECT_EQ(img.height, 300);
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
    EXPECT_EQ(
        run(std::string(cmd) + " scenarios/paper-fig4.json --method nope --out /tmp/x").status, 2)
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
  // The grid's cell belongs to the grid method: not checked while another method plans.
  EXPECT_EQ(r.out.find("planner.grid.cell_km"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("planner.rrtstar.iterations: 0 is out of range"), std::string::npos)
      << r.out;
}

// A grid cell too fine for the field is refused when, and only when, the grid method is chosen:
// by the file, by --method or by compare's --methods (exit 2, the file and the key named).
TEST(Cli, AGridCellTooFineIsRefusedOnlyWhenTheGridMethodIsChosen) {
  const fs::path paper = paperWith("fine-cell-paper", [](nlohmann::json& j) {
    j["planner"]["grid"] = {{"cell_km", 0.001}};
  });
  EXPECT_EQ(run("validate " + paper.string()).status, 0);
  const std::string named =
      paper.string() + ": planner.grid.cell_km: 0.001 km cuts the battlefield into";
  for (const std::string& cmd :
       {"plan " + paper.string() + " --method grid",
        "compare " + paper.string() + " --methods paper,grid --out /tmp/uavsim-fine-cell"}) {
    const Result r = run(cmd);
    EXPECT_EQ(r.status, 2) << cmd << "\n" << r.out;
    EXPECT_NE(r.out.find(named), std::string::npos) << cmd << "\n" << r.out;
  }
  const fs::path grid = paperWith("fine-cell-grid", [](nlohmann::json& j) {
    j["planner"]["method"] = "grid";
    j["planner"]["grid"] = {{"cell_km", 0.001}};
  });
  const Result r = run("validate " + grid.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(
      r.out.find(grid.string() + ": planner.grid.cell_km: 0.001 km cuts the battlefield into"),
      std::string::npos)
      << r.out;
}

// The world flies a refined plan as it flies a paper plan; the summary names the method and
// gives the flown track on the yardstick; two runs give the same summary.
TEST(Cli, ARefinedMissionIsFlownRecordedAndRepeatable) {
  const fs::path a = scratch("refined-a"), b = scratch("refined-b");
  for (const fs::path& d : {a, b}) {
    const Result r = run(
        "run scenarios/paper-fig4.json --method refined --no-figures --quiet --out " + d.string());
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
  EXPECT_NEAR(s["track"]["cost_fine"]["fuel"].get<double>(), s["track"]["length_km"].get<double>(),
              1e-6);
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
    const uav::render::Image png =
        uav::render::readPng((out / "compare.png").string());  // throws naming the file
    EXPECT_EQ(png.width, 480);
    EXPECT_EQ(png.height, 480);
  }
  const fs::path a = scratch("compare-a"), b = scratch("compare-b");
  for (const fs::path& d : {a, b})
    ASSERT_EQ(run("compare scenarios/paper-fig4.json --methods refined,paper --no-timings --out " +
                  d.string())
                  .status,
              0);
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

namespace {

// The method registry, as the program shows it and as docs/planner.md carries it.
TEST(Cli, MethodsListsTheRegistryAndDocsPlannerCarriesTheSameTable) {
  const Result markdown = run("methods --markdown");
  ASSERT_EQ(markdown.status, 0) << markdown.out;
  const std::string doc = uav::test::slurp("docs/planner.md");
  const std::string begin = "<!-- uavsim methods --markdown -->\n", end = "<!-- end -->";
  const size_t from = doc.find(begin);
  ASSERT_NE(from, std::string::npos) << "docs/planner.md has no methods table";
  const size_t to = doc.find(end, from);
  ASSERT_NE(to, std::string::npos);
  EXPECT_EQ(doc.substr(from + begin.size(), to - from - begin.size()), markdown.out)
      << "run `uavsim methods --markdown` and paste it into docs/planner.md";

  const Result json = run("methods --json");
  ASSERT_EQ(json.status, 0) << json.out;
  const nlohmann::json rows = nlohmann::json::parse(json.out);
  ASSERT_GE(rows.size(), 4u);
  EXPECT_EQ(rows[0]["name"], "paper");
  EXPECT_EQ(rows[2]["settings_key"], "planner.grid");

  // --method's help and its refusal name every method of the registry.
  const Result help = run("plan --help");
  for (const auto& row : rows)
    EXPECT_NE(help.out.find(row["name"].get<std::string>()), std::string::npos) << row;
  const Result bad =
      run("compare scenarios/paper-fig4.json --out /tmp/uavsim-cli-test-x "
          "--methods paper,astar");
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_NE(bad.out.find("\"astar\" is not a method (paper, refined, grid, rrtstar)"),
            std::string::npos)
      << bad.out;
}

}  // namespace

namespace {

// A team's allocation from the command line: every target once, the value the objective's.
TEST(Cli, AllocateGivesEveryTargetToOneUavOfTheTeamAndRefusesABadUav) {
  for (const std::string objective : {"total_cost", "makespan"}) {
    const Result r =
        run("allocate scenarios/paper-fig4.json --uav 3600,100 --uav 2000,3900,0.5 "
            "--objective " +
            objective + " --json");
    ASSERT_EQ(r.status, 0) << r.out;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["uavs"].size(), 3u);
    std::vector<std::string> seen;
    double sum = 0.0, most = 0.0;
    for (const auto& u : j["uavs"]) {
      for (const auto& t : u["targets"]) seen.push_back(t);
      sum += u["value"].get<double>();
      most = std::max(most, u["value"].get<double>());
    }
    std::sort(seen.begin(), seen.end());
    EXPECT_EQ(seen, (std::vector<std::string>{"T1", "T2", "T3"})) << objective;
    EXPECT_TRUE(j["unassigned"].empty());
    EXPECT_NEAR(j["value"].get<double>(), objective == "makespan" ? most : sum, 1e-9 * sum);
    EXPECT_EQ(j["uavs"][2]["speed_km_s"], 0.5);
  }
  // The exact and the fast method agree on three targets; a UAV in a kill zone gets nothing.
  const Result exact = run("allocate scenarios/paper-fig4.json --uav 1200,1200 --method exact");
  EXPECT_EQ(exact.status, 0) << exact.out;
  EXPECT_NE(exact.out.find("U2 from (1200.0, 1200.0) km at 0.250 km/s: none (it can reach no "
                           "target)"),
            std::string::npos)
      << exact.out;
  // A target walled in by kill zones is out of every UAV's reach: a negative answer, status 1.
  const Result walled = run("allocate tests/sim/data/walled-target.json");
  EXPECT_EQ(walled.status, 1) << walled.out;
  EXPECT_NE(walled.out.find("1 target, 1 UAV,"), std::string::npos) << walled.out;
  EXPECT_NE(walled.out.find("no UAV can reach: T1"), std::string::npos) << walled.out;
  for (const std::string bad : {"--uav 4000", "--uav 1,2,0", "--uav 5000,0", "--uav a,b",
                                "--objective fastest", "--method best"}) {
    const Result r = run("allocate scenarios/paper-fig4.json " + bad);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.out;
    EXPECT_NE(r.out.find(bad.substr(0, bad.find(' '))), std::string::npos) << r.out;
  }
}

}  // namespace

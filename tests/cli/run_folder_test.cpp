// A run folder holds one run, written by one process: a run into a folder holding another run's
// files is refused, or with --force clears uavsim's files (only those) first; a run into a folder
// that another uavsim is writing into is refused at once, naming its pid; two runs started at
// once into one folder never mix their files.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli/run_command.h"
#include "sanitized.h"

namespace {

namespace fs = std::filesystem;
using uav::test::CommandResult;
using uav::test::runCommand;
using uav::test::slurp;
using uav::test::uavsim;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("uavsim-run-folder-" + name);
  fs::remove_all(d);
  return d;
}

/// Every file under `dir`, relative to it, sorted.
std::vector<std::string> filesUnder(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (!e.is_directory()) out.push_back(e.path().lexically_relative(dir).generic_string());
  std::sort(out.begin(), out.end());
  return out;
}

/// Starts `args` with stdout and stderr into `log`; returns its pid.
pid_t startLogged(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = fork();
  if (pid != 0) return pid;
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0 || dup2(fd, STDOUT_FILENO) < 0 || dup2(fd, STDERR_FILENO) < 0) _exit(126);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  execv(argv[0], argv.data());
  _exit(127);
}

/// The exit status of `pid`, -1 when a signal ended it.
int exitStatus(pid_t pid) {
  int raw = 0;
  waitpid(pid, &raw, 0);
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

TEST(RunFolder, ARunIntoAFolderHoldingAnotherRunsFilesIsRefusedOrWithForceClearsThem) {
  const fs::path out = scratch("second");
  CommandResult r = uavsim(
      "run scenarios/paper-fig4.json --quiet --size 160x120 --frames "
      "--frame-every 2000 --out " +
      out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  ASSERT_TRUE(fs::exists(out / "leg-3.png"));
  ASSERT_TRUE(fs::exists(out / "frames/frame-00000.png"));
  std::ofstream(out / "notes.txt") << "the user's";
  std::ofstream(out / "frames/keep.txt") << "the user's too";
  const std::vector<std::string> before = filesUnder(out);
  const std::string summary = slurp(out / "summary.json");

  // k-change has one leg: the paper run's leg-2.png, leg-3.png and frames would stay beside it.
  r = uavsim("run scenarios/k-change.json --quiet --no-figures --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(
      r.out.find(out.string() + " holds another run's files (figure.png, frames/frame-00000.png"),
      std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("--force"), std::string::npos) << r.out;
  EXPECT_EQ(filesUnder(out), before) << "refused: nothing touched";
  EXPECT_EQ(slurp(out / "summary.json"), summary);

  r = uavsim("run scenarios/k-change.json --quiet --no-figures --force --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(filesUnder(out),
            (std::vector<std::string>{"frames/keep.txt", "notes.txt", "plans.json", "scenario.json",
                                      "summary.json", "track.csv"}));
  EXPECT_EQ(nlohmann::json::parse(slurp(out / "summary.json"))["scenario"], "k-change");
  EXPECT_EQ(slurp(out / "notes.txt"), "the user's");
  fs::remove_all(out);
}

// A run killed before its summary leaves frames (or a temporary of a named write): those are
// another run's files too. Names uavsim does not write are the user's, whatever they look like.
TEST(RunFolder, AKilledRunsLeftoversAreAnotherRunsFilesAndLookAlikesAreTheUsers) {
  const fs::path out = scratch("leftovers");
  fs::create_directories(out / "frames");
  std::ofstream(out / "frames/frame-00012.png") << "a frame of a killed run";
  std::ofstream(out / ".track.csv.uavsim-4242.tmp") << "a part of a killed run's track";
  const std::vector<std::string> mine{
      "frame-1.png",      "frames/frame-12.jpg",        "leg-one.png",
      "summary.json.bak", ".summary.json.uavsim-x.tmp", "figure.PNG"};
  for (const std::string& f : mine) std::ofstream(out / f) << "the user's";

  CommandResult r =
      uavsim("run scenarios/k-change.json --quiet --no-figures --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(
      r.out.find("holds another run's files (.track.csv.uavsim-4242.tmp, frames/frame-00012.png)"),
      std::string::npos)
      << r.out;

  r = uavsim("run scenarios/k-change.json --quiet --no-figures --force --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_FALSE(fs::exists(out / "frames/frame-00012.png"));
  EXPECT_FALSE(fs::exists(out / ".track.csv.uavsim-4242.tmp"));
  for (const std::string& f : mine) EXPECT_EQ(slurp(out / f), "the user's") << f;
  fs::remove_all(out);
}

// While a run writes into a folder, a second run into it (even with --force) exits 2 at once,
// naming the first's pid; the first goes on untouched and lets the lock go when it ends.
TEST(RunFolder, ARunIntoAFolderAnotherUavsimIsWritingIntoIsRefusedAtOnceNamingItsPid) {
  const fs::path out = scratch("locked");
  const fs::path log = fs::temp_directory_path() / "uavsim-run-folder-locked.log";
  // A frame at every step: long enough to be running while the second run tries.
  const pid_t first =
      startLogged({UAVSIM_EXE, "run", "scenarios/paper-fig4.json", "--out", out.string(),
                   "--no-figures", "--frames", "--frame-every", "1", "--size", "64x64", "--quiet"},
                  log);
  // Its second frame comes from the loop, where SIGTERM stops the run after a step.
  const std::string pid = std::to_string(first) + "\n";
  for (int i = 0; i < 1200 && !fs::exists(out / "frames/frame-00001.png"); ++i) usleep(50000);
  ASSERT_TRUE(fs::exists(out / "frames/frame-00001.png")) << slurp(log);
  ASSERT_EQ(slurp(out / ".uavsim.lock"), pid) << "the first run holds the lock";

  const auto t0 = std::chrono::steady_clock::now();
  const CommandResult second =
      runCommand("timeout 120 " + std::string(UAVSIM_EXE) +
                 " run scenarios/k-change.json --no-figures --force --out " + out.string());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(second.status, 2) << second.out;
  EXPECT_NE(second.out.find("another uavsim is writing into " + out.string() + " (pid " +
                            std::to_string(first) + ")"),
            std::string::npos)
      << second.out;
  EXPECT_LT(seconds, kSanitizedBuild ? 60.0 : 10.0) << "refused at once, not after waiting";
  EXPECT_TRUE(fs::exists(out / "frames/frame-00000.png"))
      << "--force removed nothing of a run in progress";

  kill(first, SIGTERM);
  EXPECT_EQ(exitStatus(first), 128 + SIGTERM) << slurp(log);
  EXPECT_FALSE(fs::exists(out / ".uavsim.lock")) << "the lock file goes with the lock";
  EXPECT_EQ(nlohmann::json::parse(slurp(out / "summary.json"))["scenario"], "paper-fig4");
  fs::remove_all(out);
  fs::remove(log);
}

// Two runs of different missions started at the same moment into one folder, many times: one
// runs, the other is refused (by the lock, or by the finished run's files); the folder holds
// the record of one run, its summary, scenario and track agreeing.
TEST(RunFolder, TwoRunsStartedAtOnceIntoOneFolderNeverMixTheirFiles) {
  const fs::path base = scratch("concurrent");
  fs::create_directories(base);
  // A second mission: the paper's with another name and another weight, so another track.
  nlohmann::json other = nlohmann::json::parse(slurp("scenarios/paper-fig4.json"));
  other["name"] = "paper-fig4-k02";
  other["planner"]["k"] = 0.2;
  const fs::path otherFile = base / "other.json";
  std::ofstream(otherFile) << other.dump(2);

  const int trials = kSanitizedBuild ? 4 : 16;
  int lockRefusals = 0;
  for (int t = 0; t < trials; ++t) {
    SCOPED_TRACE("trial " + std::to_string(t));
    const fs::path out = base / ("run-" + std::to_string(t));
    const fs::path logA = base / ("a-" + std::to_string(t) + ".log");
    const fs::path logB = base / ("b-" + std::to_string(t) + ".log");
    const pid_t a = startLogged({UAVSIM_EXE, "run", "scenarios/paper-fig4.json", "--out",
                                 out.string(), "--no-figures", "--quiet"},
                                logA);
    const pid_t b = startLogged(
        {UAVSIM_EXE, "run", otherFile.string(), "--out", out.string(), "--no-figures", "--quiet"},
        logB);
    const int sa = exitStatus(a), sb = exitStatus(b);
    const bool ranA = sa == 0 || sa == 1, ranB = sb == 0 || sb == 1;
    EXPECT_TRUE(ranA != ranB) << "exactly one runs: statuses " << sa << ", " << sb << "\n"
                              << slurp(logA) << slurp(logB);
    EXPECT_EQ(ranA ? sb : sa, 2) << slurp(logA) << slurp(logB);
    const std::string refusal = slurp(ranA ? logB : logA);
    lockRefusals += refusal.find("another uavsim is writing into") != std::string::npos;
    EXPECT_TRUE(refusal.find("another uavsim is writing into") != std::string::npos ||
                refusal.find("holds another run's files") != std::string::npos)
        << refusal;

    // One run's record: the summary's scenario is scenario.json's, its steps the track's rows.
    const nlohmann::json summary = nlohmann::json::parse(slurp(out / "summary.json"));
    const nlohmann::json scenario = nlohmann::json::parse(slurp(out / "scenario.json"));
    EXPECT_EQ(summary["scenario"], scenario["name"]);
    EXPECT_EQ(summary["scenario"], ranA ? "paper-fig4" : "paper-fig4-k02");
    std::istringstream track(slurp(out / "track.csv"));
    size_t rows = 0;
    for (std::string line; std::getline(track, line);) ++rows;
    EXPECT_EQ(rows, summary["steps"].get<size_t>() + 1) << "one row per step and the header";
    const CommandResult exported =
        uavsim("export " + out.string() + " --format geojson --out " +
               (base / ("run-" + std::to_string(t) + ".geojson")).string());
    EXPECT_EQ(exported.status, 0) << exported.out;
  }
  // Started together, the two overlap nearly always: the lock is what refuses most of them.
  EXPECT_GT(lockRefusals, 0);
  fs::remove_all(base);
}

}  // namespace

// Crash-safe outputs: a run killed with SIGKILL at any moment leaves only whole files (each
// present output parses), a folder cleared with --force holds the old run's files or the new
// run's, never both, and a full disk is bad input (exit 2) with nothing half-written.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "cli/run_command.h"
#include "render/png_reader.h"
#include "sanitized.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using uav::test::slurp;

// A frame-writing run of the paper mission: many files over its whole length.
std::vector<std::string> runArgs(const fs::path& out) {
  return {UAVSIM_EXE,      "run",        "scenarios/paper-fig4.json",
          "--out",         out.string(), "--frames",
          "--frame-every", "25",         "--size",
          "320x240",       "--quiet"};
}

// Starts uavsim with `args`; optionally with a file size limit (bytes, SIGXFSZ ignored so a
// write past it fails with EFBIG, as on a full disk).
pid_t start(const std::vector<std::string>& args, long fileSizeLimit = -1) {
  const pid_t pid = fork();
  if (pid != 0) return pid;
  if (!std::freopen("/dev/null", "w", stdout)) _exit(126);
  if (fileSizeLimit >= 0) {
    signal(SIGXFSZ, SIG_IGN);
    const rlimit lim{static_cast<rlim_t>(fileSizeLimit), static_cast<rlim_t>(fileSizeLimit)};
    setrlimit(RLIMIT_FSIZE, &lim);
  }
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  execv(argv[0], argv.data());
  _exit(127);
}

int wait(pid_t pid) {
  int raw = 0;
  waitpid(pid, &raw, 0);
  return raw;
}

// Every file under `dir` is an output uavsim names and is whole: JSON parses, the CSV has its
// header's columns on every line and ends with a newline, PNGs decode.
void expectWholeOutputs(const fs::path& dir, const std::string& what) {
  if (!fs::exists(dir)) return;  // killed before it made the folder: nothing, which is whole
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_directory()) continue;
    const std::string name = e.path().filename().string();
    const std::string ext = e.path().extension().string();
    const std::string body = slurp(e.path());
    SCOPED_TRACE(what + ": " + e.path().string());
    // The lock a killed run leaves, unlocked, with its pid (docs/run-output.md).
    if (name == ".uavsim.lock") {
      EXPECT_TRUE(body.empty() || body.back() == '\n') << body;
      continue;
    }
    EXPECT_NE(name.front(), '.') << "a temporary file left behind";
    if (ext == ".json") {
      EXPECT_TRUE(nlohmann::json::accept(body));
    } else if (ext == ".csv") {
      ASSERT_FALSE(body.empty());
      EXPECT_EQ(body.back(), '\n');
      std::istringstream lines(body);
      std::string header, line;
      std::getline(lines, header);
      const auto columns = std::count(header.begin(), header.end(), ',');
      while (std::getline(lines, line))
        EXPECT_EQ(std::count(line.begin(), line.end(), ','), columns);
    } else if (ext == ".png") {
      EXPECT_NO_THROW((void)uav::render::readPng(e.path().string())) << e.path();
    } else {
      ADD_FAILURE() << "not an output of uavsim run";
    }
  }
}

TEST(CrashSafety, SigkillAtAnyMomentLeavesOnlyWholeFiles) {
  const fs::path base = fs::temp_directory_path() / "uavsim-crash-safety";
  fs::remove_all(base);
  // How long a whole run takes here, so the kills spread over all of it.
  const fs::path full = base / "full";
  const auto t0 = Clock::now();
  ASSERT_EQ(WEXITSTATUS(wait(start(runArgs(full)))), 0);
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  expectWholeOutputs(full, "an unkilled run");
  const std::string oldSummary = slurp(full / "summary.json");

  std::mt19937_64 rng(20261215);
  std::uniform_real_distribution<double> when(0.0, 1.1 * seconds);
  // Three kills in a sanitized build, where a run takes ten times as long (tests/sanitized.h).
  const int kills = kSanitizedBuild ? 3 : 10;
  for (int i = 0; i < kills; ++i) {
    // Even kills: a fresh folder. Odd kills: with --force over a folder of a finished run's
    // outputs, dated an hour back, which go before any new file comes: never both runs' files.
    const fs::path out = base / ("kill-" + std::to_string(i));
    const auto anHourAgo = fs::file_time_type::clock::now() - std::chrono::hours(1);
    if (i % 2) {
      fs::copy(full, out, fs::copy_options::recursive);
      for (const auto& e : fs::recursive_directory_iterator(out))
        if (!e.is_directory()) fs::last_write_time(e.path(), anHourAgo);
    }
    const double at = when(rng);
    std::vector<std::string> args = runArgs(out);
    if (i % 2) args.push_back("--force");
    const pid_t pid = start(args);
    usleep(static_cast<useconds_t>(at * 1e6));
    kill(pid, SIGKILL);
    wait(pid);
    const std::string what = "killed after " + std::to_string(at) + " s";
    expectWholeOutputs(out, what);
    if (i % 2) {
      size_t oldFiles = 0, newFiles = 0;
      for (const auto& e : fs::recursive_directory_iterator(out)) {
        if (e.is_directory() || e.path().filename() == ".uavsim.lock") continue;
        (fs::last_write_time(e.path()) < anHourAgo + std::chrono::minutes(1) ? oldFiles
                                                                             : newFiles)++;
      }
      EXPECT_TRUE(oldFiles == 0 || newFiles == 0)
          << what << ": " << oldFiles << " files of the old run beside " << newFiles << " new";
      // The summary of a deterministic run: old and new are the same bytes but for timings, so
      // a whole one is what matters (parsed above); its outcome is the run's.
      if (fs::exists(out / "summary.json")) {
        const nlohmann::json j = nlohmann::json::parse(slurp(out / "summary.json"));
        EXPECT_EQ(j["outcome"], nlohmann::json::parse(oldSummary)["outcome"]) << what;
      }
    }
  }
  fs::remove_all(base);
}

// A video is written by ffmpeg as it goes. When uavsim is killed, ffmpeg (in a session of its
// own) sees its input end and closes the file: a playable video of the frames so far.
TEST(CrashSafety, AVideoOfAKilledRunIsClosedAndPlayable) {
  const fs::path out = fs::temp_directory_path() / "uavsim-crash-video";
  fs::remove_all(out);
  const fs::path video = out / "mission.mp4";
  const pid_t pid =
      start({UAVSIM_EXE, "run", "scenarios/paper-fig4.json", "--out", out.string(), "--no-figures",
             "--video", video.string(), "--frame-every", "1", "--size", "320x240", "--quiet"});
  for (int i = 0; i < 600 && !(fs::exists(video) && fs::file_size(video) > 0); ++i) usleep(50000);
  usleep(500000);
  kill(pid, SIGKILL);
  wait(pid);
  // ffmpeg finishes on its own; until then the file is still being written.
  std::string duration;
  for (int i = 0; i < 100 && duration.empty(); ++i) {
    usleep(100000);
    const uav::test::CommandResult probe = uav::test::runCommand(
        "ffprobe -v quiet -show_entries format=duration -of csv=p=0 " + video.string());
    if (probe.status == 0 && std::atof(probe.out.c_str()) > 0.0) duration = probe.out;
  }
  EXPECT_FALSE(duration.empty()) << "ffprobe never read " << video;
  EXPECT_FALSE(fs::exists(out / "summary.json")) << "killed before the end: no summary yet";
  fs::remove_all(out);
}

TEST(CrashSafety, AFullDiskIsBadInputAndLeavesNothingHalfWritten) {
  // The device that is always full: a frame written to it fails, exit 2, the path named.
  const uav::test::CommandResult full = uav::test::runCommand(
      std::string(UAVSIM_EXE) +
      " render scenarios/paper-fig4.json --at 0 --size 64x64 --out /dev/full");
  const std::string& out = full.out;
  EXPECT_EQ(full.status, 2) << out;
  EXPECT_NE(out.find("/dev/full"), std::string::npos) << out;
  EXPECT_NE(out.find("disk full?"), std::string::npos) << out;

  // A disk that fills up during a run (a 20 kB file size limit: the summary fits, the figures
  // do not): exit 2 naming the file, and every file left is whole.
  const fs::path dir = fs::temp_directory_path() / "uavsim-full-disk";
  fs::remove_all(dir);
  const int raw = wait(start({UAVSIM_EXE, "run", "scenarios/paper-fig4.json", "--out", dir.string(),
                              "--size", "320x240", "--quiet"},
                             20000));
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 2);
  expectWholeOutputs(dir, "a full disk");
  EXPECT_FALSE(fs::exists(dir / "figure.png")) << "the figure does not fit: not there at all";
  fs::remove_all(dir);
}

}  // namespace

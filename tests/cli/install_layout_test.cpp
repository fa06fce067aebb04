// The program as installed (`cmake --install`, the .deb): its version is the project's, and
// run from <prefix>/bin it takes the files it ships from <prefix>/share/uavsim instead of the
// source tree it was built from.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "cli/run_command.h"

namespace {

namespace fs = std::filesystem;
using uav::test::CommandResult;
using uav::test::runCommand;
using uav::test::slurp;
using uav::test::uavsim;

/// VERSION of `project(uavsim VERSION ...)` in the top CMakeLists.txt (tests run from the
/// source root).
std::string projectVersion() {
  std::smatch m;
  const std::string cmake = slurp("CMakeLists.txt");
  if (!std::regex_search(cmake, m, std::regex(R"(project\(uavsim VERSION ([0-9.]+))"))) return "?";
  return m[1];
}

TEST(InstalledCli, VersionIsTheProjectsVersion) {
  const CommandResult r = uavsim("--version");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out, "uavsim " + projectVersion() + "\n");
}

TEST(InstalledCli, ReportRunsTheScriptOfTheInstallTreeItRunsFrom) {
  const fs::path prefix = fs::temp_directory_path() / "uavsim-installed-cli";
  fs::remove_all(prefix);
  fs::create_directories(prefix / "bin");
  fs::create_directories(prefix / "share/uavsim/scripts");
  fs::copy_file(UAVSIM_EXE, prefix / "bin/uavsim");
  // A stand-in for campaign_report.py that says it ran: the real one would draw the same PNG
  // from either place, which would not tell them apart.
  std::ofstream(prefix / "share/uavsim/scripts/campaign_report.py")
      << "import sys\nopen(sys.argv[2], 'w').write('drawn by the installed script')\n";
  std::ofstream(prefix / "one.json") << R"({"name": "one",
    "generate": {"family": "uniform", "count": 1, "seed": 3, "size_km": 300, "radars": 4,
                 "sams": 0, "targets": [1, 1], "moves": 0}})";
  const std::string exe = (prefix / "bin/uavsim").string(), out = (prefix / "out").string();
  ASSERT_EQ(
      runCommand(exe + " campaign " + (prefix / "one.json").string() + " --out " + out + " --quiet")
          .status,
      0);
  const CommandResult r = runCommand(exe + " report --quiet " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(slurp(prefix / "out/report.png").substr(0, 40), "drawn by the installed script");

  // The build tree's program, with no share/uavsim beside it, still runs the source tree's
  // script: a real PNG.
  ASSERT_EQ(uavsim("report --quiet " + out).status, 0);
  EXPECT_EQ(slurp(prefix / "out/report.png").substr(1, 3), "PNG");
  fs::remove_all(prefix);
}

}  // namespace

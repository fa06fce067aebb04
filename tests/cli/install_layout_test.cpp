// The program as installed (`cmake --install`, the .deb): its version is the project's.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "cli/run_command.h"

namespace {

namespace fs = std::filesystem;
using uav::test::CommandResult;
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

}  // namespace

#include "cli/data_files.h"

#include <cstdlib>
#include <system_error>

namespace uav::cli {

std::optional<std::filesystem::path> installedDataDir() {
  std::error_code ec;
  // The running program itself, symlinks resolved (a /usr/local/bin link to the real file
  // finds the real prefix).
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) return std::nullopt;
  // UAVSIM_BIN_TO_DATA_DIR: the install's data folder relative to its bin folder
  // ("../share/uavsim"), computed by CMake from the install directories (src/cli/CMakeLists.txt).
  const std::filesystem::path dir = (exe.parent_path() / UAVSIM_BIN_TO_DATA_DIR).lexically_normal();
  if (!std::filesystem::is_directory(dir, ec)) return std::nullopt;
  return dir;
}

std::string reportScriptPath() {
  if (const char* override = std::getenv("UAVSIM_REPORT_SCRIPT")) return override;
  if (const auto data = installedDataDir()) return (*data / "scripts/campaign_report.py").string();
  return UAVSIM_SOURCE_SCRIPT_DIR "/campaign_report.py";
}

}  // namespace uav::cli

#pragma once
// Where the program finds the files it ships beside itself (today the report figure's script):
// installed (`cmake --install`, the .deb) they live in <prefix>/share/uavsim, found from the
// program's own location, so a moved prefix works too; run from a build tree, the program uses
// the source tree it was built from, as before.
#include <filesystem>
#include <optional>
#include <string>

namespace uav::cli {

/// <prefix>/share/uavsim when this program runs as <prefix>/bin/uavsim of an installed tree (the
/// folder exists there), nullopt otherwise (a build tree, or /proc not mounted).
std::optional<std::filesystem::path> installedDataDir();

/// scripts/campaign_report.py: $UAVSIM_REPORT_SCRIPT if set, else the installed copy
/// (<prefix>/share/uavsim/scripts), else the source tree's scripts/ (a build tree's program).
std::string reportScriptPath();

}  // namespace uav::cli

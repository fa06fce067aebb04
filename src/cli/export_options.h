#pragma once
// `uavsim export RUNDIR` and `uavsim run --export`: which format, where, and the QGroundControl
// options (docs/export.md).
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "geo/export.h"

namespace uav::cli {

struct ExportRequest {
  std::string format;  ///< geojson, kml or qgc-plan
  std::string out;     ///< the file
};

struct ExportOptions {
  geo::QgcOptions qgc;
  std::string track = "flown";  ///< "flown" or "planned", for qgc-plan
  void add(CLI::App& cmd);
};

/// The formats, for option checks.
const std::vector<std::string>& exportFormats();

/// Writes RUNDIR's run as `format` into `out` (whole or not at all); returns a line for people.
/// Throws sim::ScenarioError (exit 2) when the scenario has no `geo` origin or a file is bad.
std::string exportRun(const std::string& runDir, const ExportRequest& request,
                      const ExportOptions& options);

}  // namespace uav::cli

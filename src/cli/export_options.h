#pragma once
// `uavsim export RUNDIR` and `uavsim run --export`: which format, where, and the QGroundControl
// options (docs/export.md).
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "geo/export.h"

namespace uav::cli {

struct ExportRequest {
  std::string format;   ///< geojson, kml or qgc-plan
  std::string out;      ///< the file (or folder, below)
  bool folder = false;  ///< out is a folder: a team's qgc-plan, one .plan per UAV
};

struct ExportOptions {
  geo::QgcOptions qgc;
  std::string track = "flown";  ///< "flown" or "planned", for qgc-plan
  void add(CLI::App& cmd);
};

/// The formats, for option checks.
const std::vector<std::string>& exportFormats();

/// A file a command writes or reads besides its exports, which no export may replace.
struct OtherFile {
  std::string what;  ///< for the message: "the --video file", "the scenario file being run"
  std::string path;
};

/// Checks, before anything is run or written, that no export would replace a file of RUNDIR's
/// record (summary.json, track.csv, plans.json, scenario.json, figure.png, leg-N.png,
/// frames/frame-N.png, its lock), a folder, one of `others`, or another export: paths are
/// compared made absolute and canonical (a/./b, a/../a/b and a symbolic link to a are a/b). A
/// request with `folder` must not be a file instead. `option` names the option in messages
/// ("--export" or "--out"). Throws CLI::ValidationError (exit 2) naming the option and the file.
void checkExportPaths(const std::string& runDir, const std::vector<ExportRequest>& requests,
                      const std::vector<OtherFile>& others, const std::string& option);

/// Throws io::InputError (exit 2) "RUNDIR/scenario.json: geo: missing ..." when the scenario
/// has no `geo` origin.
void requireGeoOrigin(const sim::Scenario& scenario, const std::string& runDir);

/// Writes RUNDIR's run (a lone UAV's; a team's is team_export.h's) as `format` into `out`
/// (whole or not at all); returns a line for people. Throws io::InputError (exit 2) when the
/// scenario has no `geo` origin or a file of RUNDIR is bad (geo::loadRunRecord says which and
/// where).
std::string exportRun(const std::string& runDir, const ExportRequest& request,
                      const ExportOptions& options);

}  // namespace uav::cli

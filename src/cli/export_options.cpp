#include "cli/export_options.h"

#include <filesystem>
#include <system_error>

#include "cli/option_checks.h"
#include "geo/run_record.h"
#include "io/atomic_file.h"
#include "io/json/json_reader.h"
#include "io/run_folder.h"

namespace uav::cli {
namespace {

namespace fs = std::filesystem;

// The path as the file system resolves it: absolute, symbolic links of its existing part
// followed, "." and ".." gone.
fs::path resolved(const std::string& path) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(path, ec);
  if (ec) return fs::path(path).lexically_normal();
  const fs::path canonical = fs::weakly_canonical(absolute, ec);
  return ec ? absolute.lexically_normal() : canonical;
}

// What of the run folder's record `file` would replace, or "" when none.
std::string recordFileAt(const fs::path& runDir, const fs::path& file) {
  const fs::path inside = file.lexically_relative(runDir);
  if (inside.empty() || *inside.begin() == "..") return "";
  const std::string name = inside.generic_string();
  if (name == io::kRunLockName) return "lock file";
  if (name == "frames") return "frames/ folder";
  return io::isRunOutputName(name) ? name : "";
}

}  // namespace

const std::vector<std::string>& exportFormats() {
  static const std::vector<std::string> formats{"geojson", "kml", "qgc-plan"};
  return formats;
}

void ExportOptions::add(CLI::App& cmd) {
  addNumberOption(cmd, "--altitude-m", qgc.altitudeM,
                  NumberRule::from(0, 1e5, "a height in metres"),
                  "qgc-plan: waypoint altitude above home, m (default 100)");
  addNumberOption(cmd, "--tolerance-m", qgc.toleranceM,
                  NumberRule::from(0.01, 1e6, "a distance in metres"),
                  "qgc-plan: the track lies within this of the waypoints, m (default 50)");
  cmd.add_option("--track", track, "qgc-plan: flown (default) or planned (the first plan)")
      ->check(CLI::IsMember({"flown", "planned"}));
}

void checkExportPaths(const std::string& runDir, const std::vector<ExportRequest>& requests,
                      const std::vector<OtherFile>& others, const std::string& option) {
  const fs::path dir = resolved(runDir);
  std::vector<fs::path> seen;
  for (size_t i = 0; i < requests.size(); ++i) {
    const ExportRequest& r = requests[i];
    const std::string named = option == "--export" ? "\"" + r.format + "=" + r.out + "\"" : r.out;
    const fs::path file = resolved(r.out);
    std::error_code ec;
    if (r.folder) {
      if (fs::is_regular_file(file, ec))
        throw CLI::ValidationError(option, named +
                                               ": a team's plans go into a folder (one .plan per "
                                               "UAV), and that is a file");
    } else if (file == dir || fs::is_directory(file, ec)) {
      throw CLI::ValidationError(option, named + " is a folder, expected a file");
    }
    const std::string record = recordFileAt(dir, file);
    if (!record.empty())
      throw CLI::ValidationError(option, named + " would replace the run's " + record + " in " +
                                             runDir +
                                             ": write the export outside the run's "
                                             "record (another name, or another folder)");
    for (const OtherFile& other : others)
      if (!other.path.empty() && file == resolved(other.path))
        throw CLI::ValidationError(option,
                                   named + " would replace " + other.what + ", " + other.path);
    for (size_t j = 0; j < seen.size(); ++j)
      if (seen[j] == file)
        throw CLI::ValidationError(option, "\"" + requests[j].format + "=" + requests[j].out +
                                               "\" and " + named + " are one file (" +
                                               file.string() + "): give each export its own");
    seen.push_back(file);
  }
}

void requireGeoOrigin(const sim::Scenario& scenario, const std::string& runDir) {
  if (!scenario.geo)
    throw io::InputError({runDir + "/scenario.json: geo: missing: the scenario has no geo "
                                   "origin, so its km have no place on the Earth; add \"geo\": "
                                   "{\"origin_deg\": [LAT, LON]} (docs/scenario-format.md)"});
}

std::string exportRun(const std::string& runDir, const ExportRequest& request,
                      const ExportOptions& options) {
  const geo::RunRecord run = geo::loadRunRecord(runDir);
  requireGeoOrigin(run.scenario, runDir);
  const geo::GeoReference reference(*run.scenario.geo);
  std::string text, what;
  if (request.format == "geojson") {
    text = geo::exportGeoJson(run, reference);
  } else if (request.format == "kml") {
    text = geo::exportKml(run, reference);
  } else {
    geo::QgcOptions qgc = options.qgc;
    qgc.plannedTrack = options.track == "planned";
    size_t waypoints = 0;
    text = geo::exportQgcPlan(run, reference, qgc, waypoints);
    what = " (" + std::to_string(waypoints) + " waypoints within " +
           io::json::formatNumber(qgc.toleranceM) + " m of the " + options.track + " track)";
  }
  io::writeFileAtomically(request.out, text);
  return request.out + ": " + request.format + " of " + run.scenario.name + what;
}

}  // namespace uav::cli

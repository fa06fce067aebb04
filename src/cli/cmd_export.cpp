// `uavsim export RUNDIR --format geojson|kml|qgc-plan --out FILE`: a run (a lone UAV's or a
// team's) for GIS and autopilot tools (docs/export.md); `uavsim import-threats FILE.geojson
// --origin LAT,LON`: a GIS layer of points into a scenario's "threats".
#include <cstdio>
#include <iostream>

#include "cli/commands.h"
#include "cli/export_options.h"
#include "cli/option_checks.h"
#include "cli/team_export.h"
#include "geo/team_record.h"
#include "geo/threat_import.h"
#include "io/atomic_file.h"

namespace uav::cli {

Runner addExportCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "export", "Export a run folder as GeoJSON, KML or a QGroundControl .plan (needs geo)");
  struct Options {
    std::string runDir;
    ExportRequest request;
    ExportOptions options;
  };
  auto opt = std::make_shared<Options>();
  addPathOption(*cmd, "rundir", opt->runDir, "The --out folder of uavsim run", "a folder")
      ->required();
  cmd->add_option("--format", opt->request.format, "geojson, kml or qgc-plan")
      ->required()
      ->check(CLI::IsMember(exportFormats()));
  addPathOption(*cmd, "--out", opt->request.out,
                "Output file (a team's qgc-plan: a folder, one ID.plan per UAV)")
      ->required();
  opt->options.add(*cmd);
  return [opt]() {
    // A team's run folder exports every UAV; its qgc-plan is a folder of a .plan per UAV.
    const bool team = geo::isTeamRunFolder(opt->runDir);
    opt->request.folder = team && opt->request.format == "qgc-plan";
    checkExportPaths(opt->runDir, {opt->request}, {}, "--out");
    if (team) {
      for (const std::string& line : exportTeamRun(opt->runDir, opt->request, opt->options))
        std::cout << line << "\n";
      return int(kOk);
    }
    std::cout << exportRun(opt->runDir, opt->request, opt->options) << "\n";
    return int(kOk);
  };
}

Runner addImportThreatsCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "import-threats", "Turn a GeoJSON layer of points into a scenario's \"threats\" object");
  struct Options {
    std::string file;
    std::string origin;
    std::string out;
  };
  auto opt = std::make_shared<Options>();
  addPathOption(*cmd, "file", opt->file, "GeoJSON FeatureCollection of Points")->required();
  cmd->add_option("--origin", opt->origin, "LAT,LON of the battlefield's (0, 0) km")->required();
  addPathOption(*cmd, "--out", opt->out, "Write the threats object here (default: stdout)");
  return [opt]() {
    double lat = 0, lon = 0;
    char comma = 0, rest = 0;
    if (std::sscanf(opt->origin.c_str(), "%lf%c%lf%c", &lat, &comma, &lon, &rest) != 3 ||
        comma != ',' || !(lat >= -90 && lat <= 90) || !(lon >= -180 && lon <= 180))
      throw CLI::ValidationError("--origin", "\"" + opt->origin +
                                                 "\" is not LAT,LON in degrees (latitude in "
                                                 "[-90, 90], longitude in [-180, 180])");
    const geo::ThreatLayer layer = geo::importThreatLayer(opt->file, sim::GeoSpec{lat, lon});
    const std::string text = layer.threats.dump(2) + "\n";
    if (opt->out.empty()) {
      std::cout << text;
    } else {
      io::writeFileAtomically(opt->out, text);
    }
    // On stderr: stdout may be the threats themselves.
    if (const std::string skipped = geo::skippedSummary(layer, opt->file); !skipped.empty())
      std::cerr << skipped << "\n";
    return int(kOk);
  };
}

}  // namespace uav::cli

#include "cli/export_options.h"

#include "cli/option_checks.h"
#include "geo/run_record.h"
#include "io/atomic_file.h"
#include "sim/json_reader.h"

namespace uav::cli {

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

std::string exportRun(const std::string& runDir, const ExportRequest& request,
                      const ExportOptions& options) {
  const geo::RunRecord run = geo::loadRunRecord(runDir);
  if (!run.scenario.geo)
    throw sim::ScenarioError({runDir + "/scenario.json: geo: missing: the scenario has no geo "
                              "origin, so its km have no place on the Earth; add \"geo\": "
                              "{\"origin_deg\": [LAT, LON]} (docs/scenario-format.md)"});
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
           sim::json::formatNumber(qgc.toleranceM) + " m of the " + options.track + " track)";
  }
  io::writeFileAtomically(request.out, text);
  return request.out + ": " + request.format + " of " + run.scenario.name + what;
}

}  // namespace uav::cli

#include "cli/team_export.h"

#include <utility>

#include "geo/export.h"
#include "geo/geo_reference.h"
#include "geo/run_features.h"
#include "geo/team_record.h"
#include "io/atomic_file.h"
#include "io/errors.h"
#include "io/json/json_reader.h"

namespace uav::cli {
namespace {

/// DIR/ID.plan for every UAV that set off, each from the UAV's own track, home and cruise speed.
std::vector<std::string> exportPlans(const geo::TeamRecord& team,
                                     const geo::GeoReference& reference, const std::string& dir,
                                     const ExportOptions& options) {
  geo::QgcOptions qgc = options.qgc;
  qgc.plannedTrack = options.track == "planned";
  std::vector<std::pair<std::string, std::string>> files;  // path, text
  std::vector<std::string> lines;
  for (const geo::TeamUavRecord& uav : team.uavs) {
    if (uav.run.plans["plans"].empty()) continue;  // it never set off: no mission
    if (qgc.plannedTrack && geo::firstPlanPath(uav.run).empty())
      throw io::InputError({team.dir + "/plans-" + uav.id +
                            ".json: no plan with a path to export (--track planned)"});
    size_t waypoints = 0;
    const std::string path = dir + "/" + uav.id + ".plan";
    files.emplace_back(path, geo::exportQgcPlan(uav.run, reference, qgc, waypoints));
    lines.push_back(path + ": qgc-plan of " + uav.id + " (" + std::to_string(waypoints) +
                    " waypoints within " + io::json::formatNumber(qgc.toleranceM) + " m of the " +
                    options.track + " track)");
  }
  // Written once all are made: a UAV that cannot be exported leaves no other UAV's plan behind.
  io::ensureDirectory(dir);
  for (const auto& [path, text] : files) io::writeFileAtomically(path, text);
  if (lines.empty())
    lines.push_back(dir + ": no UAV of " + team.scenario.name + " set off: no .plan");
  return lines;
}

}  // namespace

std::vector<std::string> exportTeamRun(const std::string& runDir, const ExportRequest& request,
                                       const ExportOptions& options) {
  const geo::TeamRecord team = geo::loadTeamRecord(runDir);
  requireGeoOrigin(team.scenario, runDir);
  const geo::GeoReference reference(*team.scenario.geo);
  if (request.format == "qgc-plan") return exportPlans(team, reference, request.out, options);
  const std::string text = request.format == "geojson" ? geo::exportGeoJson(team, reference)
                                                       : geo::exportKml(team, reference);
  io::writeFileAtomically(request.out, text);
  return {request.out + ": " + request.format + " of " + team.scenario.name + " (" +
          std::to_string(team.uavs.size()) + " UAVs)"};
}

}  // namespace uav::cli

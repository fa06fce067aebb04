#pragma once
/// `uavsim run TEAM --export` and `uavsim export` of a team's run folder (docs/export.md, "A
/// team"): GeoJSON and KML one file with every UAV, qgc-plan a folder with a .plan per UAV.
#include <string>
#include <vector>

#include "cli/export_options.h"

namespace uav::cli {

/// Reads the team's run in RUNDIR (geo::loadTeamRecord, which checks it) and writes it as
/// request.format: request.out a file for geojson and kml, a folder (created when missing) of
/// ID.plan per UAV that set off for qgc-plan. Every output is made before the first is written,
/// each written whole. Returns a line for people per file written. Throws io::InputError (exit
/// 2) when the scenario has no `geo` origin or a file of RUNDIR is bad, naming it.
std::vector<std::string> exportTeamRun(const std::string& runDir, const ExportRequest& request,
                                       const ExportOptions& options);

}  // namespace uav::cli

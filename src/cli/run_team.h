#pragma once
/// `uavsim run` on a team's scenario (docs/teams.md): flies it with team::TeamWorld and writes
/// the team's record and figure, then the exports asked for (team_export.h).
#include <string>
#include <vector>

#include "cli/export_options.h"
#include "figure/run_renderer.h"
#include "scenario/scenario.h"

namespace uav::cli {

struct TeamRunRequest {
  std::string scenarioPath;
  std::string scenarioText;  ///< the bytes run, written to scenario.json
  std::string out;           ///< the run folder, locked and taken over by the caller
  bool quiet = false;
  figure::RunRenderOptions render;     ///< figure, frames, video, layers and size
  std::vector<ExportRequest> exports;  ///< --export, checked: qgc-plan's out is a folder
  ExportOptions exportOptions;         ///< the .plan's altitude, tolerance, track
};

/// Runs it to the end (or to a signal) and writes the outputs; returns the exit status.
int runTeam(sim::Scenario scenario, const TeamRunRequest& request);

}  // namespace uav::cli

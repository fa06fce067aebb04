#pragma once
/// The figure of a team's mission (docs/teams.md): the field and roadmap as the paper's
/// figures draw them, each UAV in its own colour (initial tracks solid, replanned dashed), the
/// targets labelled with the UAVs that hit them, a legend listing the UAVs and a HUD line per
/// UAV. Reads the world; never changes it.
#include "figure/mission_scene.h"
#include "team/team_world.h"

namespace uav::figure {

/// The colour of the team's UAV `index`.
render::Color teamUavColor(size_t index);

/// The whole team mission up to the world's current time.
render::Scene teamScene(const team::TeamWorld& world, const FigureOptions& options);

}  // namespace uav::figure

#pragma once
/// The figure of a team's mission (docs/teams.md): the field and roadmap as the paper's
/// figures draw them, each UAV in its own colour (initial tracks solid, replanned dashed), the
/// targets labelled with the UAVs that hit them, a legend listing the UAVs and a HUD line per
/// UAV. Reads the world; never changes it.
#include <optional>

#include "figure/mission_scene.h"
#include "render/scene.h"
#include "team/team_world.h"

namespace uav::figure {

/// The colour of the team's UAV `index`.
render::Color teamUavColor(size_t index);

/// What a team's figure may show beyond the FigureOptions (the viewer's choices; docs/viewer.md).
/// Left empty, the figure is the one `uavsim run` and `render` draw.
struct TeamSceneOptions {
  /// Show this UAV only (index into the team): its plans, track, start, marker, legend row and
  /// HUD row; the other UAVs are left out (the field, the targets and who hit them stay).
  std::optional<size_t> onlyUav;
  /// The world rectangle shown, km (the viewer's "follow"); empty: the battlefield.
  std::optional<render::ViewRect> view;
};

/// The whole team mission up to the world's current time.
render::Scene teamScene(const team::TeamWorld& world, const FigureOptions& options,
                        const TeamSceneOptions& team = {});

}  // namespace uav::figure

#pragma once
/// Where the legend and the HUD go in a mission figure: the two corners of the plot they hide
/// least of.
#include "render/scene.h"

namespace uav::figure {

/// Sets scene.legend.position and scene.hud.corner for a figure of widthPx x heightPx: every
/// pair of distinct corners is scored by the weight of what lies under the two boxes (targets,
/// hits and the UAV weigh most, then threat markers, circles and disc unions' discs, tracks,
/// edges), ties going to the usual places (legend north-east, HUD north-west). Over a dense
/// field (its items weighing more than 50 targets) the field's weight is scaled down to that,
/// so that it does not outweigh the tracks, and the pair hiding the fewest targets, hits and
/// UAVs wins before the weights are compared. Box sizes are estimated as the renderer draws
/// them.
void placeOverlays(render::Scene& scene, int widthPx, int heightPx);

}  // namespace uav::figure

#pragma once
/// Where the legend and the HUD go in a mission figure: the two corners of the plot they hide
/// least of.
#include "render/scene.h"

namespace uav::figure {

/// Sets scene.legend.position and scene.hud.corner for a figure of widthPx x heightPx: every
/// pair of distinct corners is scored by what lies under the two boxes (targets, hits and the
/// UAV weigh most, then threat markers, circles, tracks, edges), ties going to the usual places
/// (legend north-east, HUD north-west). Box sizes are estimated as the renderer draws them.
void placeOverlays(render::Scene& scene, int widthPx, int heightPx);

}  // namespace uav::figure

#pragma once

#include <cstdint>

#include "render/scene.h"

namespace uav::render {

/// Size of a synthetic, paper-like figure.
struct SyntheticSceneSpec {
  int circles = 6;         ///< kill-zone discs
  int edges = 30;          ///< grey roadmap edges (every fifth drawn as lethal, dashed)
  int trackPoints = 60;    ///< points of each of the two tracks
  bool hud = false;        ///< show a HUD panel
  std::uint32_t seed = 7;  ///< layout of discs and edges
};

/// A deterministic figure-like scene on a 100 x 100 km battlefield: translucent kill zones with
/// radar/SAM markers, grey roadmap edges, a green initial and a red replanned track, the UAV,
/// red diamond targets with a green dotted move line from a faded old position, labels, legend
/// and title. For tests, benchmarks and docs; same spec, same scene.
Scene syntheticFigureScene(const SyntheticSceneSpec& spec = {});

}  // namespace uav::render

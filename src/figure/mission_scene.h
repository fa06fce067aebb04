#pragma once
/// Figure-style scenes of a mission, like the paper's figures: the whole mission so far
/// (figure 5), or one leg (figures 4(a)-(c)). Reads the world; never changes it.
#include <set>
#include <string>
#include <vector>

#include "figure/layers.h"
#include "render/scene.h"
#include "sim/world.h"

namespace uav::figure {

struct FigureOptions {
  std::set<Layer> hidden;  ///< default layers not drawn
  std::set<Layer> shown;   ///< optional layers drawn (Layer::Heat)
  bool hud = true;         ///< the HUD panel (time, target, k, replans, costs)
  /// Show the measured planning time in the HUD. Off by default: it is the one thing that
  /// differs between two runs, and headless figures are deterministic pixel for pixel.
  bool hudTimings = false;
  std::string title;  ///< empty = made from the scenario and the view
  /// Size of the image the scene is for, px: the legend is placed in the plot corner it hides
  /// least, which depends on how big its text is next to the plot.
  int widthPx = 1024;
  int heightPx = 1024;
};

/// One leg of a mission: the attack on one target, from its first plan to its hit (or the end).
struct Leg {
  int target = -1;           ///< scenario target index
  std::vector<int> replans;  ///< ids of the leg's successful plans; the first is its initial plan
  double startTime = 0.0;    ///< s
  double endTime = 0.0;      ///< s: the hit, or the end of the run
};

/// The legs flown so far, in order.
std::vector<Leg> missionLegs(const sim::World& world);

/// The whole mission up to the world's current time.
render::Scene missionScene(const sim::World& world, const FigureOptions& options);

/// One leg only: its initial and replanned tracks, the track flown during it, its target and
/// the target's moves. No HUD (it would describe the world after the leg). `legIndex` is 0-based
/// into missionLegs().
render::Scene legScene(const sim::World& world, size_t legIndex, const FigureOptions& options);

}  // namespace uav::figure

#pragma once
/// Which labels of a figure are drawn: the LabelFit::Always ones, and those LabelFit::IfRoom ones
/// that fit. Pure geometry on pixel boxes, so it is tested without GL and gives the same answer
/// on every run (greedy, in the labels' order).
#include <cstddef>
#include <vector>

#include "render/plot_layout.h"

namespace uav::render {

/// A label's text box on the figure, px.
struct LabelBox {
  PixelRect box;
  bool ifRoom = false;  ///< LabelFit::IfRoom: drawn only where it fits
};

/// Something an IfRoom label must not cover, and how far it must keep from it, px.
struct LabelObstacle {
  PixelRect box;
  float gapPx = 0.0f;
};

/// How far apart two drawn labels (and a label and the legend or HUD) stay, px: labels that
/// touch read as one.
inline constexpr float kLabelGapPx = 2.0f;

/// For each label, whether it is drawn. Every Always label is, and an IfRoom label keeps
/// kLabelGapPx from it. An IfRoom label is drawn, in order, when its box lies wholly inside
/// `area`, keeps clear of every obstacle (by the obstacle's gap) and keeps kLabelGapPx from every
/// label drawn before it, while fewer than `maxIfRoom` IfRoom labels are drawn. Obstacles are
/// looked up in a grid of buckets, so thousands of markers cost little.
std::vector<bool> placeLabels(const std::vector<LabelBox>& labels,
                              const std::vector<LabelObstacle>& obstacles, const PixelRect& area,
                              size_t maxIfRoom);

/// True when a and b come closer than `gapPx` (boxes that overlap, for gap 0; touching is
/// allowed).
bool boxesClash(const PixelRect& a, const PixelRect& b, float gapPx);

}  // namespace uav::render

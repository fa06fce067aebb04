#pragma once
/// Where a heat map's colour bar goes: a vertical bar in the right margin, beside the plot and
/// as tall as it, ticks and their labels right of the bar, the title right of those, turned to
/// read bottom to top. Off the data by construction: the plot area shrinks to make room.
#include <string>
#include <vector>

#include "render/legend_layout.h"
#include "render/plot_layout.h"
#include "render/scene.h"

namespace uav::render {

struct ColorBarTickLayout {
  float y = 0.0f;       ///< px, the tick's row (whole pixel)
  PixelPoint labelPos;  ///< top-left of its label
  std::string label;
};

struct ColorBarLayout {
  bool visible = false;
  PixelRect bar;  ///< the gradient, px
  std::vector<ColorBarTickLayout> ticks;
  float tickLengthPx = 0.0f;  ///< outward, right of the bar
  PixelPoint titleCentre;     ///< centre of the turned title
};

/// Width the colour bar of `scene` takes right of the plot area, px; 0 without a heat map.
float colorBarReservePx(const Scene& scene, float fontPx, const TextWidthFn& textWidth);

/// The colour bar of `heat` beside `plotArea`.
ColorBarLayout layoutColorBar(const HeatMap& heat, const PixelRect& plotArea, float fontPx,
                              const TextWidthFn& textWidth);

}  // namespace uav::render

#pragma once

#include <functional>
#include <string>
#include <vector>

#include "render/draw_items.h"
#include "render/plot_layout.h"
#include "render/scene.h"

namespace uav::render {

/// Where one legend row's sample and text go, px.
struct LegendRowLayout {
  PixelRect sample;    ///< the sample's box (line across its middle, marker at its centre)
  PixelPoint textPos;  ///< top-left of the text
};

/// The legend box and its rows, px.
struct LegendLayout {
  bool visible = false;
  PixelRect box;
  std::vector<LegendRowLayout> rows;
};

/// Measures a text's width in px with the body font.
using TextWidthFn = std::function<float(const std::string&)>;

/// Places the legend inside the plot area's corner chosen by `legend.position`, sizing it to the
/// widest label. `fontPx` is the body text line height. Not visible when it has no entries or
/// does not fit inside the plot area.
LegendLayout layoutLegend(const Legend& legend, const PixelRect& plotArea, float fontPx,
                          const TextWidthFn& textWidth);

/// The line and marker samples of the legend, in pixel space, for the GL passes.
SceneGeometry legendSampleGeometry(const Legend& legend, const LegendLayout& layout);

}  // namespace uav::render

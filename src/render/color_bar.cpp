#include "render/color_bar.h"

#include <algorithm>
#include <cmath>

namespace uav::render {
namespace {

struct Spacing {
  float gap, barWidth, tick, labelGap, titleGap;
};

// Proportions of the body font, as the axes' margins are.
Spacing spacingFor(float fontPx) {
  return {std::round(0.9f * fontPx), std::round(0.9f * fontPx), std::round(0.35f * fontPx),
          std::round(0.3f * fontPx), std::round(0.6f * fontPx)};
}

float widestLabel(const HeatMap& heat, const TextWidthFn& textWidth) {
  float w = 0.0f;
  for (const ColorBarTick& t : heat.ticks) w = std::max(w, textWidth(t.label));
  return w;
}

}  // namespace

float colorBarReservePx(const Scene& scene, float fontPx, const TextWidthFn& textWidth) {
  if (!scene.heat) return 0.0f;
  const Spacing s = spacingFor(fontPx);
  const float title = scene.heat->title.empty() ? 0.0f : s.titleGap + fontPx;
  return std::ceil(s.gap + s.barWidth + s.tick + s.labelGap + widestLabel(*scene.heat, textWidth) +
                   title);
}

ColorBarLayout layoutColorBar(const HeatMap& heat, const PixelRect& plotArea, float fontPx,
                              const TextWidthFn& textWidth) {
  ColorBarLayout layout;
  layout.visible = true;
  const Spacing s = spacingFor(fontPx);
  const float x0 = plotArea.x1 + s.gap;
  layout.bar = PixelRect{x0, plotArea.y0, x0 + s.barWidth, plotArea.y1};
  layout.tickLengthPx = s.tick;
  const float span = heat.high > heat.low ? heat.high - heat.low : 1.0f;
  const float labelX = layout.bar.x1 + s.tick + s.labelGap;
  for (const ColorBarTick& t : heat.ticks) {
    if (t.value < heat.low || t.value > heat.high) continue;
    const float share = (t.value - heat.low) / span;
    // Whole pixels, inside the bar: a tick at either end sits on the bar's last row.
    const float y = std::clamp(std::floor(plotArea.y1 - share * plotArea.height()), plotArea.y0,
                               plotArea.y1 - 1.0f);
    layout.ticks.push_back({y, PixelPoint{labelX, std::round(y + 0.5f - 0.5f * fontPx)}, t.label});
  }
  const float titleX = labelX + widestLabel(heat, textWidth) + s.titleGap + 0.5f * fontPx;
  layout.titleCentre =
      PixelPoint{std::round(titleX), std::round(0.5f * (plotArea.y0 + plotArea.y1))};
  return layout;
}

}  // namespace uav::render

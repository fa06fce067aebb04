#include "render/legend_layout.h"

#include <algorithm>
#include <cmath>

namespace uav::render {

LegendLayout layoutLegend(const Legend& legend, const PixelRect& plotArea, float fontPx,
                          const TextWidthFn& textWidth) {
  LegendLayout layout;
  if (legend.entries.empty()) return layout;
  layout.visible = true;
  const float padX = std::round(0.55f * fontPx);
  const float padY = std::round(0.35f * fontPx);
  const float sampleW = std::round(2.6f * fontPx);
  const float gap = std::round(0.5f * fontPx);
  const float inset = std::round(0.6f * fontPx);
  float rowH = std::round(1.35f * fontPx);
  float maxText = 0.0f;
  for (const LegendEntry& entry : legend.entries) {
    maxText = std::max(maxText, textWidth(entry.label));
    if (entry.marker) rowH = std::max(rowH, std::ceil(entry.marker->sizePx + 4.0f));
  }
  const float boxW = std::ceil(padX + sampleW + gap + maxText + padX);
  const float boxH = std::ceil(2.0f * padY + rowH * static_cast<float>(legend.entries.size()));
  if (boxW > plotArea.width() - 2.0f * inset || boxH > plotArea.height() - 2.0f * inset) {
    return LegendLayout{};  // does not fit inside the axes (a thumbnail): no legend
  }
  const bool east =
      legend.position == LegendPosition::NorthEast || legend.position == LegendPosition::SouthEast;
  const bool north =
      legend.position == LegendPosition::NorthEast || legend.position == LegendPosition::NorthWest;
  const float x0 = east ? plotArea.x1 - inset - boxW : plotArea.x0 + inset;
  const float y0 = north ? plotArea.y0 + inset : plotArea.y1 - inset - boxH;
  layout.box = PixelRect{x0, y0, x0 + boxW, y0 + boxH};
  for (std::size_t i = 0; i < legend.entries.size(); ++i) {
    const float top = y0 + padY + rowH * static_cast<float>(i);
    LegendRowLayout row;
    row.sample = PixelRect{x0 + padX, top, x0 + padX + sampleW, top + rowH};
    row.textPos = PixelPoint{x0 + padX + sampleW + gap, std::round(top + 0.5f * (rowH - fontPx))};
    layout.rows.push_back(row);
  }
  return layout;
}

SceneGeometry legendSampleGeometry(const Legend& legend, const LegendLayout& layout) {
  SceneGeometry geometry;
  if (!layout.visible) return geometry;
  const PixelRect everywhere{-1e6f, -1e6f, 1e6f, 1e6f};
  for (std::size_t i = 0; i < legend.entries.size() && i < layout.rows.size(); ++i) {
    const LegendEntry& entry = legend.entries[i];
    const PixelRect& r = layout.rows[i].sample;
    // Pixel-centre row for thin lines so 1 px samples are crisp.
    const float midY = std::floor(0.5f * (r.y0 + r.y1)) + 0.5f;
    if (entry.line && !entry.line->color.invisible() && entry.line->widthPx > 0.0f) {
      LineBatch batch;
      batch.color = entry.line->color;
      batch.widthPx = entry.line->widthPx;
      batch.style = entry.line->style;
      appendPolyline(batch, {PixelPoint{r.x0, midY}, PixelPoint{r.x1, midY}}, everywhere);
      geometry.lineBatches.push_back(std::move(batch));
    }
    if (entry.marker) {
      const LegendMarker& m = *entry.marker;
      geometry.markers.push_back(markerInstance(PixelPoint{0.5f * (r.x0 + r.x1), midY}, m.shape,
                                                m.sizePx, m.fill, m.stroke, m.strokeWidthPx, 0.0));
    }
  }
  return geometry;
}

}  // namespace uav::render

#pragma once

#include <optional>
#include <string>
#include <vector>

#include "render/color_bar.h"
#include "render/legend_layout.h"
#include "render/plot_layout.h"
#include "render/scene.h"

struct ImDrawList;
struct ImFont;

/// The text and frame of a figure, drawn with Dear ImGui (call between ImGuiLayer::beginFrame
/// and endFrame). Positions are pixels, origin top-left.
namespace uav::render {

/// Fonts and sizes the overlay draws with.
struct OverlayFonts {
  ImFont* body = nullptr;
  ImFont* title = nullptr;
  float bodyPx = 13.0f;   ///< body line height, px
  float titlePx = 16.0f;  ///< title line height, px
};

/// Width of `text` in px with `font` at `sizePx`.
float textWidth(ImFont* font, float sizePx, const std::string& text);

/// Scene labels at their anchors, clipped to the plot area: every LabelFit::Always label, and
/// the LabelFit::IfRoom ones that fit (render/label_placement.h): clear of each other, of the
/// markers, of polylines marked labelsKeepOff (tracks) and of `overlays` (the legend and HUD
/// boxes, px).
void drawLabels(ImDrawList* list, const OverlayFonts& fonts, const Scene& scene,
                const PlotTransform& transform, const std::vector<PixelRect>& overlays);

/// Axes box, inward ticks on all four sides, tick labels (left and bottom) and axis labels.
void drawAxes(ImDrawList* list, const OverlayFonts& fonts, const Scene& scene,
              const PlotLayout& layout);

/// The colour bar's frame, ticks, tick labels and title; the gradient is drawn by GL under it.
void drawColorBar(ImDrawList* list, const OverlayFonts& fonts, const HeatMap& heat,
                  const ColorBarLayout& layout);

/// Legend box, patch samples and texts; line and marker samples are drawn by GL on top.
void drawLegendBox(ImDrawList* list, const OverlayFonts& fonts, const Legend& legend,
                   const LegendLayout& layout);

/// Title lines centred above the plot area.
void drawTitle(ImDrawList* list, const OverlayFonts& fonts, const std::string& title,
               const PixelRect& plotArea);

/// Height of the title block in px (0 for an empty title).
float titleHeight(const OverlayFonts& fonts, const std::string& title);

/// Where drawHud puts the HUD panel, px; none when it is not shown.
std::optional<PixelRect> hudBox(const OverlayFonts& fonts, const Hud& hud,
                                const PixelRect& plotArea);

/// The HUD panel: an ImGui window with a key column and a value column, top-left in the plot
/// area. Its size is computed from the text, so it never depends on earlier frames.
void drawHud(const OverlayFonts& fonts, const Hud& hud, const PixelRect& plotArea);

}  // namespace uav::render

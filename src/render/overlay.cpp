#include "render/overlay.h"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <vector>

#include "render/label_placement.h"
#include "render/palette.h"

namespace uav::render {
namespace {

ImU32 toImColor(const Color& c) {
  auto channel = [](float v) {
    return static_cast<unsigned>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
  };
  return IM_COL32(channel(c.r), channel(c.g), channel(c.b), channel(c.a));
}

ImVec4 toImVec4(const Color& c) {
  return ImVec4(c.r, c.g, c.b, c.a);
}

ImVec2 textSize(ImFont* font, float sizePx, const std::string& text) {
  return font->CalcTextSizeA(sizePx, FLT_MAX, 0.0f, text.data(), text.data() + text.size());
}

void addText(ImDrawList* list, ImFont* font, float sizePx, float x, float y, const Color& color,
             const std::string& text) {
  // Whole pixels: glyphs stay crisp and the output does not depend on sub-pixel positions.
  list->AddText(font, sizePx, ImVec2(std::round(x), std::round(y)), toImColor(color), text.data(),
                text.data() + text.size());
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find('\n', start);
    lines.push_back(text.substr(start, end == std::string::npos ? end : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return lines;
}

}  // namespace

float textWidth(ImFont* font, float sizePx, const std::string& text) {
  return textSize(font, sizePx, text).x;
}

void drawLabels(ImDrawList* list, const OverlayFonts& fonts, const Scene& scene,
                const PlotTransform& transform, const std::vector<PixelRect>& overlays) {
  if (scene.labels.empty()) return;
  const PixelRect& area = transform.plotArea();
  // Where each label's text goes (top-left and size, px), and whether it is drawn at all.
  struct Placed {
    float x = 0.0f, y = 0.0f;
    ImVec2 size;
  };
  std::vector<Placed> placed(scene.labels.size());
  std::vector<LabelBox> boxes;
  std::vector<size_t> boxOf(scene.labels.size(), SIZE_MAX);
  bool anyIfRoom = false;
  for (size_t i = 0; i < scene.labels.size(); ++i) {
    const Label& label = scene.labels[i];
    if (label.text.empty() || label.color.invisible()) continue;
    const PixelPoint anchor = transform.toPixel(label.anchorKm);
    // An IfRoom label off the plot is never drawn: not even measured (dense fields have many).
    if (label.fit == LabelFit::IfRoom &&
        (anchor.x < area.x0 || anchor.x > area.x1 || anchor.y < area.y0 || anchor.y > area.y1))
      continue;
    const ImVec2 size = textSize(fonts.body, fonts.bodyPx, label.text);
    float x = anchor.x + label.offsetXPx;
    float y = anchor.y - label.offsetYPx;
    if (label.hAlign == HAlign::Center) x -= 0.5f * size.x;
    if (label.hAlign == HAlign::Right) x -= size.x;
    if (label.vAlign == VAlign::Middle) y -= 0.5f * size.y;
    if (label.vAlign == VAlign::Bottom) y -= size.y;
    placed[i] = Placed{x, y, size};
    anyIfRoom = anyIfRoom || label.fit == LabelFit::IfRoom;
    // The box as drawn: whole pixels, and the background's padding.
    const float pad = label.background.invisible() ? 0.0f : 2.0f;
    boxOf[i] = boxes.size();
    boxes.push_back({PixelRect{std::round(x) - pad, std::round(y) - (pad > 0.0f ? 1.0f : 0.0f),
                               std::round(x + size.x) + pad,
                               std::round(y + size.y) + (pad > 0.0f ? 1.0f : 0.0f)},
                     label.fit == LabelFit::IfRoom});
  }
  std::vector<bool> drawn(boxes.size(), true);
  if (anyIfRoom) {
    // A label that is drawn only where it fits covers no marker and no track either (touching
    // is fine: a label sits beside its own marker), and keeps clear of the legend and the HUD.
    std::vector<LabelObstacle> obstacles;
    for (const PixelRect& o : overlays) obstacles.push_back({o, kLabelGapPx});
    for (const Marker& m : scene.markers) {
      const PixelPoint at = transform.toPixel(m.positionKm);
      const float half = 0.5f * (m.sizePx + m.strokeWidthPx);
      obstacles.push_back({PixelRect{at.x - half, at.y - half, at.x + half, at.y + half}, 0.0f});
    }
    // Tracks: their segments in pieces of at most 8 px, so that a long diagonal leg blocks only
    // the pixels near it, not its whole bounding box.
    for (const Polyline& line : scene.polylines) {
      if (!line.labelsKeepOff) continue;
      const float half = 0.5f * std::max(line.widthPx, 1.0f) + 1.0f;
      for (size_t k = 1; k < line.pointsKm.size(); ++k) {
        const PixelPoint a = transform.toPixel(line.pointsKm[k - 1]);
        const PixelPoint b = transform.toPixel(line.pointsKm[k]);
        const float length = std::hypot(b.x - a.x, b.y - a.y);
        if (!std::isfinite(length)) continue;
        const int pieces = std::clamp(static_cast<int>(std::ceil(length / 8.0f)), 1, 4096);
        for (int p = 0; p < pieces; ++p) {
          const float t0 = static_cast<float>(p) / pieces, t1 = static_cast<float>(p + 1) / pieces;
          const float x0 = a.x + t0 * (b.x - a.x), y0 = a.y + t0 * (b.y - a.y);
          const float x1 = a.x + t1 * (b.x - a.x), y1 = a.y + t1 * (b.y - a.y);
          obstacles.push_back({PixelRect{std::min(x0, x1) - half, std::min(y0, y1) - half,
                                         std::max(x0, x1) + half, std::max(y0, y1) + half},
                               0.0f});
        }
      }
    }
    drawn = placeLabels(boxes, obstacles, area, scene.maxFittedLabels);
  }
  list->PushClipRect(ImVec2(area.x0, area.y0), ImVec2(area.x1, area.y1), true);
  for (size_t i = 0; i < scene.labels.size(); ++i) {
    if (boxOf[i] == SIZE_MAX || !drawn[boxOf[i]]) continue;
    const Label& label = scene.labels[i];
    const float x = placed[i].x, y = placed[i].y;
    const ImVec2 size = placed[i].size;
    if (x > area.x1 || y > area.y1 || x + size.x < area.x0 || y + size.y < area.y0) continue;
    if (!label.background.invisible()) {
      const float pad = 2.0f;
      list->AddRectFilled(ImVec2(std::round(x) - pad, std::round(y) - 1.0f),
                          ImVec2(std::round(x + size.x) + pad, std::round(y + size.y) + 1.0f),
                          toImColor(label.background));
    }
    addText(list, fonts.body, fonts.bodyPx, x, y, label.color, label.text);
  }
  list->PopClipRect();
}

void drawAxes(ImDrawList* list, const OverlayFonts& fonts, const Scene& scene,
              const PlotLayout& layout) {
  if (!scene.axes.show) return;
  const PixelRect& a = layout.plotArea;
  const ImU32 axisColor = toImColor(palette::axis);
  const float f = fonts.bodyPx;
  const float tick = std::max(3.0f, std::round(0.42f * f));
  const double step = tickStepFor(scene.view, scene.axes);

  // Ticks at whole pixels (ImGui adds the half-pixel offset), inward, on all four sides.
  for (double t : tickPositions(scene.view.xMinKm, scene.view.xMaxKm, step)) {
    double px = 0.0;
    double unused = 0.0;
    layout.transform.toPixel(t, scene.view.yMinKm, px, unused);
    const float x = std::clamp(std::floor(static_cast<float>(px)), a.x0, a.x1 - 1.0f);
    list->AddLine(ImVec2(x, a.y1 - 1.0f), ImVec2(x, a.y1 - 1.0f - tick), axisColor, 1.0f);
    list->AddLine(ImVec2(x, a.y0), ImVec2(x, a.y0 + tick), axisColor, 1.0f);
    const std::string text = formatTick(t, step);
    const float w = textWidth(fonts.body, f, text);
    addText(list, fonts.body, f, x + 0.5f - 0.5f * w, a.y1 + 0.45f * f, palette::axis, text);
  }
  for (double t : tickPositions(scene.view.yMinKm, scene.view.yMaxKm, step)) {
    double unused = 0.0;
    double py = 0.0;
    layout.transform.toPixel(scene.view.xMinKm, t, unused, py);
    const float y = std::clamp(std::floor(static_cast<float>(py)), a.y0, a.y1 - 1.0f);
    list->AddLine(ImVec2(a.x0, y), ImVec2(a.x0 + tick, y), axisColor, 1.0f);
    list->AddLine(ImVec2(a.x1 - 1.0f, y), ImVec2(a.x1 - 1.0f - tick, y), axisColor, 1.0f);
    const std::string text = formatTick(t, step);
    const float w = textWidth(fonts.body, f, text);
    addText(list, fonts.body, f, a.x0 - 0.45f * f - w, y + 0.5f - 0.5f * f, palette::axis, text);
  }
  list->AddRect(ImVec2(a.x0, a.y0), ImVec2(a.x1, a.y1), axisColor, 0.0f, 0, 1.0f);

  if (!scene.axes.xLabel.empty()) {
    const float w = textWidth(fonts.body, f, scene.axes.xLabel);
    addText(list, fonts.body, f, 0.5f * (a.x0 + a.x1) - 0.5f * w, a.y1 + 1.55f * f, palette::text,
            scene.axes.xLabel);
  }
  if (!scene.axes.yLabel.empty()) {
    // Draw horizontally, then turn the new vertices a quarter turn counter-clockwise about the
    // label's centre (exact, so glyphs stay crisp).
    float maxTickW = 0.0f;
    for (double t : tickPositions(scene.view.yMinKm, scene.view.yMaxKm, step)) {
      maxTickW = std::max(maxTickW, textWidth(fonts.body, f, formatTick(t, step)));
    }
    const float w = textWidth(fonts.body, f, scene.axes.yLabel);
    const float cx = std::round(a.x0 - 0.45f * f - maxTickW - 0.4f * f - 0.5f * f);
    const float cy = std::round(0.5f * (a.y0 + a.y1));
    const int first = list->VtxBuffer.Size;
    addText(list, fonts.body, f, cx - 0.5f * w, cy - 0.5f * f, palette::text, scene.axes.yLabel);
    for (int i = first; i < list->VtxBuffer.Size; ++i) {
      ImVec2& p = list->VtxBuffer[i].pos;
      const float dx = p.x - cx;
      const float dy = p.y - cy;
      p = ImVec2(cx + dy, cy - dx);
    }
  }
}

void drawColorBar(ImDrawList* list, const OverlayFonts& fonts, const HeatMap& heat,
                  const ColorBarLayout& layout) {
  if (!layout.visible) return;
  const ImU32 axisColor = toImColor(palette::axis);
  const PixelRect& b = layout.bar;
  list->AddRect(ImVec2(b.x0, b.y0), ImVec2(b.x1, b.y1), axisColor, 0.0f, 0, 1.0f);
  for (const ColorBarTickLayout& t : layout.ticks) {
    list->AddLine(ImVec2(b.x1 - 1.0f, t.y), ImVec2(b.x1 + layout.tickLengthPx, t.y), axisColor,
                  1.0f);
    addText(list, fonts.body, fonts.bodyPx, t.labelPos.x, t.labelPos.y, palette::axis, t.label);
  }
  if (heat.title.empty()) return;
  // Drawn horizontally, then turned a quarter turn counter-clockwise about its centre, as the y
  // axis label (exact, so glyphs stay crisp): it reads bottom to top.
  const float w = textWidth(fonts.body, fonts.bodyPx, heat.title);
  const float cx = layout.titleCentre.x, cy = layout.titleCentre.y;
  // ImGui drops glyphs outside the clip rectangle before they are turned; the title lies along
  // the right margin, so unturned it may run past the image's edge.
  list->PushClipRect(ImVec2(-1e5f, -1e5f), ImVec2(1e5f, 1e5f), false);
  const int first = list->VtxBuffer.Size;
  addText(list, fonts.body, fonts.bodyPx, cx - 0.5f * w, cy - 0.5f * fonts.bodyPx, palette::text,
          heat.title);
  for (int i = first; i < list->VtxBuffer.Size; ++i) {
    ImVec2& p = list->VtxBuffer[i].pos;
    const float dx = p.x - cx;
    const float dy = p.y - cy;
    p = ImVec2(cx + dy, cy - dx);
  }
  list->PopClipRect();
}

void drawLegendBox(ImDrawList* list, const OverlayFonts& fonts, const Legend& legend,
                   const LegendLayout& layout) {
  if (!layout.visible) return;
  const PixelRect& b = layout.box;
  list->AddRectFilled(ImVec2(b.x0, b.y0), ImVec2(b.x1, b.y1), toImColor(palette::legendFill));
  list->AddRect(ImVec2(b.x0, b.y0), ImVec2(b.x1, b.y1), toImColor(palette::legendBorder), 0.0f, 0,
                1.0f);
  for (std::size_t i = 0; i < legend.entries.size() && i < layout.rows.size(); ++i) {
    const LegendEntry& entry = legend.entries[i];
    const LegendRowLayout& row = layout.rows[i];
    if (entry.patch) {
      const float h = std::round(0.7f * fonts.bodyPx);
      const float midY = std::round(0.5f * (row.sample.y0 + row.sample.y1));
      const ImVec2 p0(std::round(row.sample.x0 + 0.1f * row.sample.width()), midY - 0.5f * h);
      const ImVec2 p1(std::round(row.sample.x1 - 0.1f * row.sample.width()), midY + 0.5f * h);
      list->AddRectFilled(p0, p1, toImColor(entry.patch->fill));
      if (!entry.patch->stroke.invisible()) {
        list->AddRect(p0, p1, toImColor(entry.patch->stroke), 0.0f, 0, 1.0f);
      }
    }
    addText(list, fonts.body, fonts.bodyPx, row.textPos.x, row.textPos.y, palette::text,
            entry.label);
  }
}

float titleHeight(const OverlayFonts& fonts, const std::string& title) {
  if (title.empty()) return 0.0f;
  return fonts.titlePx * static_cast<float>(splitLines(title).size());
}

void drawTitle(ImDrawList* list, const OverlayFonts& fonts, const std::string& title,
               const PixelRect& plotArea) {
  if (title.empty()) return;
  const std::vector<std::string> lines = splitLines(title);
  float y = plotArea.y0 - 0.55f * fonts.bodyPx - titleHeight(fonts, title);
  for (const std::string& line : lines) {
    const float w = textWidth(fonts.title, fonts.titlePx, line);
    addText(list, fonts.title, fonts.titlePx, 0.5f * (plotArea.x0 + plotArea.x1) - 0.5f * w, y,
            palette::text, line);
    y += fonts.titlePx;
  }
}

namespace {

/// The HUD window's spacing, size and place, px: computed from the text, never from an earlier
/// frame.
struct HudFrame {
  ImVec2 padding;
  float rowGap = 0.0f;
  float columnGap = 0.0f;
  float keyW = 0.0f;
  ImVec2 size;
  ImVec2 position;
};

HudFrame hudFrame(const OverlayFonts& fonts, const Hud& hud, const PixelRect& plotArea) {
  HudFrame h;
  const float f = fonts.bodyPx;
  h.padding = ImVec2(std::round(0.55f * f), std::round(0.4f * f));
  h.rowGap = std::round(0.2f * f);
  h.columnGap = std::round(0.9f * f);
  float valueW = 0.0f;
  for (const HudRow& row : hud.rows) {
    h.keyW = std::max(h.keyW, textWidth(fonts.body, f, row.key));
    valueW = std::max(valueW, textWidth(fonts.body, f, row.value));
  }
  const float rows = static_cast<float>(hud.rows.size());
  h.size = ImVec2(std::ceil(2.0f * h.padding.x + h.keyW + h.columnGap + valueW) + 1.0f,
                  std::ceil(2.0f * h.padding.y + rows * f + (rows - 1.0f) * h.rowGap) + 1.0f);
  const float inset = std::round(0.6f * f);
  const bool east =
      hud.corner == LegendPosition::NorthEast || hud.corner == LegendPosition::SouthEast;
  const bool north =
      hud.corner == LegendPosition::NorthEast || hud.corner == LegendPosition::NorthWest;
  h.position = ImVec2(east ? std::round(plotArea.x1 - inset - h.size.x) : plotArea.x0 + inset,
                      north ? plotArea.y0 + inset : std::round(plotArea.y1 - inset - h.size.y));
  return h;
}

}  // namespace

std::optional<PixelRect> hudBox(const OverlayFonts& fonts, const Hud& hud,
                                const PixelRect& plotArea) {
  if (!hud.show || hud.rows.empty()) return std::nullopt;
  const HudFrame h = hudFrame(fonts, hud, plotArea);
  return PixelRect{h.position.x, h.position.y, h.position.x + h.size.x, h.position.y + h.size.y};
}

void drawHud(const OverlayFonts& fonts, const Hud& hud, const PixelRect& plotArea) {
  if (!hud.show || hud.rows.empty()) return;
  const HudFrame frame = hudFrame(fonts, hud, plotArea);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, frame.padding);
  ImGui::PushStyleVar(ImGuiStyleVar_ItemSpacing, ImVec2(0.0f, frame.rowGap));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 3.0f);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 1.0f);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1.0f, 1.0f));
  ImGui::PushStyleColor(ImGuiCol_WindowBg, toImVec4(palette::hudFill));
  ImGui::PushStyleColor(ImGuiCol_Border, toImVec4(palette::hudBorder));
  ImGui::PushStyleColor(ImGuiCol_Text, toImVec4(palette::hudText));
  ImGui::SetNextWindowPos(frame.position);
  ImGui::SetNextWindowSize(frame.size);
  constexpr ImGuiWindowFlags flags =
      ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoMove |
      ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
      ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoNav;
  if (ImGui::Begin("##uavsim_hud", nullptr, flags)) {
    ImGui::PushFont(fonts.body);
    for (const HudRow& row : hud.rows) {
      ImGui::PushStyleColor(ImGuiCol_Text, toImVec4(palette::hudKey));
      ImGui::TextUnformatted(row.key.data(), row.key.data() + row.key.size());
      ImGui::PopStyleColor();
      ImGui::SameLine(frame.padding.x + frame.keyW + frame.columnGap);
      ImGui::TextUnformatted(row.value.data(), row.value.data() + row.value.size());
    }
    ImGui::PopFont();
  }
  ImGui::End();
  ImGui::PopStyleColor(3);
  ImGui::PopStyleVar(5);
}

}  // namespace uav::render

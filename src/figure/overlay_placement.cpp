#include "figure/overlay_placement.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "render/palette.h"

namespace uav::figure {
namespace {

namespace pal = render::palette;
using render::LegendEntry;
using render::MarkerShape;
using render::PointKm;

/// What lies under a box of boxW x boxH px in a corner of the plot.
double clutter(const render::Scene& scene, int widthPx, int heightPx, render::LegendPosition c,
               double boxW, double boxH) {
  const render::ViewRect& v = scene.view;
  const double w = v.xMaxKm - v.xMinKm, h = v.yMaxKm - v.yMinKm;
  const double kmPerPx = std::max(w / (0.85 * widthPx), h / (0.85 * heightPx));
  const double bw = std::min(w, boxW * kmPerPx), bh = std::min(h, boxH * kmPerPx);
  const bool east =
      c == render::LegendPosition::NorthEast || c == render::LegendPosition::SouthEast;
  const bool north =
      c == render::LegendPosition::NorthEast || c == render::LegendPosition::NorthWest;
  const double x0 = east ? v.xMaxKm - bw : v.xMinKm, y0 = north ? v.yMaxKm - bh : v.yMinKm;
  auto inBox = [&](const PointKm& p) {
    return p.x() >= x0 && p.x() <= x0 + bw && p.y() >= y0 && p.y() <= y0 + bh;
  };
  double n = 0;
  // Markers (targets and the UAV above all, then threats) matter most, then circles; lines by
  // how much of them lies inside.
  for (const render::Marker& m : scene.markers) {
    const bool key = m.shape == MarkerShape::Diamond || m.shape == MarkerShape::Aircraft ||
                     m.shape == MarkerShape::Star;
    n += inBox(m.positionKm) ? (key ? 40 : 10) : 0;  // never hide a target or the UAV
  }
  for (const render::Circle& cc : scene.circles) n += inBox(cc.centreKm) ? 6 : 0;
  for (const render::Polyline& l : scene.polylines) {
    // Tracks and moves are the figure's story: a 20 km piece of one weighs like a tenth of a
    // threat marker; a piece of Voronoi edge a tenth of that.
    const double weight =
        l.color == pal::voronoiEdge || l.color == pal::lethalVoronoiEdge ? 0.1 : 1.0;
    // A sample every 20 km of arc length, however densely the line is drawn (a flown track has
    // a vertex per km), so a line weighs by its length inside the box.
    constexpr double kSpacingKm = 20.0;
    double toNext = 0.5 * kSpacingKm;
    for (size_t i = 1; i < l.pointsKm.size(); ++i) {
      const PointKm a = l.pointsKm[i - 1], d = l.pointsKm[i] - a;
      const double len = d.norm();
      double at = toNext;
      for (; at < len; at += kSpacingKm) n += inBox(a + d * (at / len)) ? weight : 0;
      toNext = at - len;
    }
  }
  return n;
}

}  // namespace

/// Puts the legend and the HUD in the two corners of the plot where they hide least: every
/// pair of distinct corners is scored by what lies under the two boxes (targets and the UAV
/// weigh most), ties going to the usual places (legend north-east, HUD north-west).
void placeOverlays(render::Scene& scene, int widthPx, int heightPx) {
  using render::LegendPosition;
  const bool legend = !scene.legend.entries.empty(),
             hud = scene.hud.show && !scene.hud.rows.empty();
  if (!legend && !hud) return;
  // Box sizes in px as the renderer makes them: body font 13 px at 512, 16 px at 1024 and up.
  const int side = std::min(widthPx, heightPx);
  const double font = side >= 1024 ? 16.0 : 13.0 + 3.0 * std::max(0, side - 512) / 512.0;
  size_t legendChars = 0, keyChars = 0, valueChars = 0;
  for (const LegendEntry& e : scene.legend.entries)
    legendChars = std::max(legendChars, e.label.size());
  for (const render::HudRow& r : scene.hud.rows) {
    keyChars = std::max(keyChars, r.key.size());
    valueChars = std::max(valueChars, r.value.size());
  }
  const double legendW = 56.0 + 0.55 * font * static_cast<double>(legendChars);
  const double legendH = 12.0 + 1.45 * font * static_cast<double>(scene.legend.entries.size());
  const double hudW = 2.0 * font + 0.55 * font * static_cast<double>(keyChars + valueChars);
  const double hudH = 1.4 * font + 1.2 * font * static_cast<double>(scene.hud.rows.size());

  const std::array<LegendPosition, 4> legendOrder = {
      LegendPosition::NorthEast, LegendPosition::SouthEast, LegendPosition::SouthWest,
      LegendPosition::NorthWest};
  const std::array<LegendPosition, 4> hudOrder = {
      LegendPosition::NorthWest, LegendPosition::NorthEast, LegendPosition::SouthWest,
      LegendPosition::SouthEast};
  double best = INFINITY;
  for (LegendPosition l : legendOrder) {
    for (LegendPosition h : hudOrder) {
      if (legend && hud && l == h) continue;
      const double score = (legend ? clutter(scene, widthPx, heightPx, l, legendW, legendH) : 0.0) +
                           (hud ? clutter(scene, widthPx, heightPx, h, hudW, hudH) : 0.0);
      if (score < best) {  // strict: ties keep the earlier (usual) corners
        best = score;
        scene.legend.position = l;
        scene.hud.corner = h;
      }
    }
  }
}

}  // namespace uav::figure

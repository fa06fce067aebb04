#include "figure/overlay_placement.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <vector>

#include "render/palette.h"

namespace uav::figure {
namespace {

namespace pal = render::palette;
using render::LegendEntry;
using render::MarkerShape;
using render::PointKm;

/// Something a box in a corner would hide, and how much that matters.
struct Item {
  PointKm at;
  double weight = 0.0;
  bool key = false;    ///< a target, a hit or the UAV: never hidden when a corner is free of them
  bool field = false;  ///< a threat, its disc or a Voronoi edge: the ground the story is told on
};

/// The field's items together weigh at most this much: more (thousands of threats) would
/// outweigh the tracks, which are the figure's story, and push a box over them. Paper-scale
/// fields weigh a few hundred, so their weights stand as they are.
constexpr double kFieldWeightCap = 2000.0;

/// Everything the boxes could hide, in the scene's order (the scores are summed in it), and
/// whether the field is dense (its weight was capped).
std::vector<Item> itemsOf(const render::Scene& scene, bool& dense) {
  std::vector<Item> items;
  // Markers (targets and the UAV above all, then threats) matter most, then circles; lines by
  // how much of them lies inside.
  for (const render::Marker& m : scene.markers) {
    const bool threat = m.fill == pal::radarMarkerFill || m.fill == pal::samMarkerFill;
    // The start (a square that is not a threat's) too: a mission walled in at its start is a
    // figure of the start alone.
    const bool key = m.shape == MarkerShape::Diamond || m.shape == MarkerShape::Aircraft ||
                     m.shape == MarkerShape::Star || (m.shape == MarkerShape::Square && !threat);
    items.push_back({m.positionKm, key ? 40.0 : 10.0, key, threat});
  }
  for (const render::Circle& cc : scene.circles) items.push_back({cc.centreKm, 6.0, false, true});
  for (const render::DiscUnion& u : scene.discUnions)
    for (const render::Disc& d : u.discs) items.push_back({d.centreKm, 6.0, false, true});
  // Tracks and moves are the figure's story: a 20 km piece of one weighs like a tenth of a
  // threat marker; a piece of Voronoi edge a tenth of that. A sample every 20 km of arc length,
  // however densely the line is drawn (a flown track has a vertex per km), so a line weighs by
  // its length inside the box.
  constexpr double kSpacingKm = 20.0;
  auto sample = [&](const PointKm* points, size_t n, render::Color color) {
    const bool edge = color == pal::voronoiEdge || color == pal::lethalVoronoiEdge;
    const double weight = edge ? 0.1 : 1.0;
    double toNext = 0.5 * kSpacingKm;
    for (size_t i = 1; i < n; ++i) {
      const PointKm a = points[i - 1], d = points[i] - a;
      const double len = d.norm();
      double at = toNext;
      for (; at < len; at += kSpacingKm) items.push_back({a + d * (at / len), weight, false, edge});
      toNext = at - len;
    }
  };
  // Segment sets are drawn before the polylines, and sampled in that order too.
  for (const render::SegmentSet& set : scene.segmentSets)
    for (size_t k = 0; k + 1 < set.endsKm.size(); k += 2) sample(&set.endsKm[k], 2, set.color);
  for (const render::Polyline& l : scene.polylines)
    sample(l.pointsKm.data(), l.pointsKm.size(), l.color);
  double fieldWeight = 0.0;
  for (const Item& item : items) fieldWeight += item.field ? item.weight : 0.0;
  dense = fieldWeight > kFieldWeightCap;
  if (dense) {
    const double scale = kFieldWeightCap / fieldWeight;
    for (Item& item : items) item.weight *= item.field ? scale : 1.0;
  }
  return items;
}

/// What a box hides: the key items (targets, hits, the UAV), and the weight of everything.
struct Hidden {
  int keys = 0;
  double score = 0.0;
};

/// What lies under a box of boxW x boxH px in a corner of the plot.
Hidden clutter(const std::vector<Item>& items, const render::ViewRect& v, int widthPx, int heightPx,
               render::LegendPosition c, double boxW, double boxH) {
  const double w = v.xMaxKm - v.xMinKm, h = v.yMaxKm - v.yMinKm;
  const double kmPerPx = std::max(w / (0.85 * widthPx), h / (0.85 * heightPx));
  const double bw = std::min(w, boxW * kmPerPx), bh = std::min(h, boxH * kmPerPx);
  const bool east =
      c == render::LegendPosition::NorthEast || c == render::LegendPosition::SouthEast;
  const bool north =
      c == render::LegendPosition::NorthEast || c == render::LegendPosition::NorthWest;
  const double x0 = east ? v.xMaxKm - bw : v.xMinKm, y0 = north ? v.yMaxKm - bh : v.yMinKm;
  Hidden hidden;
  for (const Item& item : items) {
    const PointKm& p = item.at;
    if (p.x() >= x0 && p.x() <= x0 + bw && p.y() >= y0 && p.y() <= y0 + bh) {
      hidden.score += item.weight;
      hidden.keys += item.key ? 1 : 0;
    }
  }
  return hidden;
}

}  // namespace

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
  // Each box's clutter in each corner once (a dense field has hundreds of thousands of items).
  bool dense = false;
  const std::vector<Item> items = itemsOf(scene, dense);
  auto index = [](LegendPosition c) { return static_cast<size_t>(c); };
  std::array<Hidden, 4> legendClutter{}, hudClutter{};
  for (LegendPosition c : legendOrder) {
    if (legend)
      legendClutter[index(c)] = clutter(items, scene.view, widthPx, heightPx, c, legendW, legendH);
    if (hud) hudClutter[index(c)] = clutter(items, scene.view, widthPx, heightPx, c, hudW, hudH);
  }
  // Over a dense field: fewest targets, hits and UAVs hidden first (its thousands of threats
  // must not outweigh the one target), then the least weight hidden. Over a paper-scale field
  // the weights alone, as the paper's figures have always been placed.
  int bestKeys = INT_MAX;
  double best = INFINITY;
  for (LegendPosition l : legendOrder) {
    for (LegendPosition h : hudOrder) {
      if (legend && hud && l == h) continue;
      const int keys = dense ? legendClutter[index(l)].keys + hudClutter[index(h)].keys : 0;
      const double score = legendClutter[index(l)].score + hudClutter[index(h)].score;
      // strict: ties keep the earlier (usual) corners
      if (keys < bestKeys || (keys == bestKeys && score < best)) {
        bestKeys = keys;
        best = score;
        scene.legend.position = l;
        scene.hud.corner = h;
      }
    }
  }
}

}  // namespace uav::figure

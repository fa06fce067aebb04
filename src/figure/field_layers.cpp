#include "figure/field_layers.h"

#include "render/palette.h"

namespace uav::figure {
namespace {

namespace pal = render::palette;
using render::Color;
using render::LineStyle;
using render::MarkerShape;

}  // namespace

void addMarker(render::Scene& scene, const planner::Vec2& p, MarkerShape shape, float sizePx,
               Color fill, Color stroke) {
  render::Marker m;
  m.positionKm = p;
  m.shape = shape;
  m.sizePx = sizePx;
  m.fill = fill;
  m.stroke = stroke;
  scene.markers.push_back(m);
}

render::Label targetLabel(const planner::Vec2& p, const std::string& id) {
  render::Label l;
  l.anchorKm = p;
  l.text = id;
  l.offsetXPx = 8.0f;
  l.offsetYPx = -4.0f;
  l.vAlign = render::VAlign::Top;
  l.color = pal::targetStroke;
  return l;
}

render::Label sideLabel(const planner::Vec2& p, const std::string& text, Color color) {
  render::Label l;
  l.anchorKm = p;
  l.text = text;
  l.offsetXPx = 6.0f;
  l.offsetYPx = 3.0f;
  l.color = color;
  return l;
}

void drawThreats(const planner::ThreatField& f, const std::set<Layer>& hidden,
                 render::Scene& scene, FieldDrawn& drawn) {
  auto shown = [&](Layer l) { return !hidden.count(l); };
  if (shown(Layer::Circles)) {
    for (const planner::Radar& r : f.radars) {
      if (r.killRadius <= 0.0) continue;
      scene.circles.push_back({r.position, r.killRadius, pal::killZoneFill, pal::killZoneStroke,
                               pal::killZoneStrokeWidthPx, false});
      drawn.killZone = true;
    }
    for (const planner::SamSite& s : f.sams) {
      if (s.range <= 0.0) continue;
      scene.circles.push_back(
          {s.position, s.range, pal::samFill, pal::samStroke, pal::killZoneStrokeWidthPx, true});
      drawn.samRange = true;
    }
  }
  if (shown(Layer::Threats)) {
    for (const planner::Radar& r : f.radars) {
      addMarker(scene, r.position, MarkerShape::Triangle, pal::radarMarkerSizePx,
                pal::radarMarkerFill, pal::radarMarkerStroke);
      if (shown(Layer::Labels)) scene.labels.push_back(sideLabel(r.position, r.id, pal::radarMarkerStroke));
      drawn.radar = true;
    }
    for (const planner::SamSite& s : f.sams) {
      addMarker(scene, s.position, MarkerShape::Square, pal::samMarkerSizePx, pal::samMarkerFill,
                pal::samMarkerStroke);
      if (shown(Layer::Labels)) scene.labels.push_back(sideLabel(s.position, s.id, pal::samMarkerStroke));
      drawn.sam = true;
    }
  }
}

void drawRoadmap(const planner::Planner& planner, const std::set<Layer>& hidden,
                 render::Scene& scene, FieldDrawn& drawn) {
  if (hidden.count(Layer::Voronoi)) return;
  const planner::VoronoiRoadmap& map = planner.roadmap();
  // Lethal edges first, so safe corridors draw over them where they meet.
  for (int pass = 0; pass < 2; ++pass) {
    for (size_t i = 0; i < map.edges.size(); ++i) {
      const bool lethal = planner.edgeCosts()[i].lethal;
      if (lethal != (pass == 0)) continue;
      render::Polyline line;
      line.pointsKm = {map.edgeStart(map.edges[i]), map.edgeEnd(map.edges[i])};
      line.color = lethal ? pal::lethalVoronoiEdge : pal::voronoiEdge;
      line.widthPx = lethal ? pal::lethalVoronoiEdgeWidthPx : pal::voronoiEdgeWidthPx;
      line.style = lethal ? LineStyle::Dashed : LineStyle::Solid;
      scene.polylines.push_back(std::move(line));
      (lethal ? drawn.lethalEdge : drawn.edge) = true;
    }
  }
}

void addFieldLegend(const FieldDrawn& d, std::vector<render::LegendEntry>& e) {
  auto line = [](Color c, float w, LineStyle s) { return render::LegendLine{c, w, s}; };
  auto mark = [](MarkerShape s, float size, Color f, Color st) {
    return render::LegendMarker{s, size, f, st, pal::markerStrokeWidthPx};
  };
  if (d.killZone || d.radar)
    e.push_back({"Radar, kill zone",
                 d.killZone ? std::optional(render::LegendPatch{pal::killZoneFill, pal::killZoneStroke})
                            : std::nullopt,
                 std::nullopt,
                 d.radar ? std::optional(mark(MarkerShape::Triangle, pal::radarMarkerSizePx,
                                              pal::radarMarkerFill, pal::radarMarkerStroke))
                         : std::nullopt});
  if (d.samRange || d.sam)
    e.push_back({"SAM site, range",
                 d.samRange ? std::optional(render::LegendPatch{pal::samFill, pal::samStroke})
                            : std::nullopt,
                 std::nullopt,
                 d.sam ? std::optional(mark(MarkerShape::Square, pal::samMarkerSizePx,
                                            pal::samMarkerFill, pal::samMarkerStroke))
                       : std::nullopt});
  if (d.edge)
    e.push_back({"Voronoi edge", std::nullopt, line(pal::voronoiEdge, 1.2f, LineStyle::Solid),
                 std::nullopt});
  if (d.lethalEdge)
    e.push_back({"Edge through a kill zone", std::nullopt,
                 line(pal::lethalVoronoiEdge, 1.2f, LineStyle::Dashed), std::nullopt});
}

}  // namespace uav::figure

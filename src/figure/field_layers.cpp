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
                 const DensityStyle& style, render::Scene& scene, FieldDrawn& drawn) {
  auto shown = [&](Layer l) { return !hidden.count(l); };
  if (shown(Layer::Circles) && !style.unionFills) {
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
  } else if (shown(Layer::Circles)) {
    // Dense: each kind of disc as one translucent layer, outlines (if any) over both.
    render::DiscUnion kill{{}, pal::killZoneFill}, sam{{}, pal::samFill};
    for (const planner::Radar& r : f.radars)
      if (r.killRadius > 0.0) kill.discs.push_back({r.position, r.killRadius});
    if (style.samRanges)
      for (const planner::SamSite& s : f.sams)
        if (s.range > 0.0) sam.discs.push_back({s.position, s.range});
    drawn.killZone = !kill.discs.empty();
    drawn.samRange = !sam.discs.empty();
    if (drawn.killZone) scene.discUnions.push_back(std::move(kill));
    if (drawn.samRange) scene.discUnions.push_back(std::move(sam));
    // Kill-zone outlines only: SAM ranges' dashed rings, a few pixels round, read as noise.
    if (style.outlineWidthPx > 0.0f) {
      const render::Color none = pal::killZoneFill.withAlpha(0.0f);
      for (const planner::Radar& r : f.radars)
        if (r.killRadius > 0.0)
          scene.circles.push_back(
              {r.position, r.killRadius, none, pal::killZoneStroke, style.outlineWidthPx, false});
    }
  }
  if (shown(Layer::Threats)) {
    auto label = [&](const planner::Vec2& p, const std::string& id, Color color) {
      if (!shown(Layer::Labels) || !style.labels) return;
      render::Label l = sideLabel(p, id, color);
      l.fit = style.labelFit;
      // Over a dense field a label needs its own ground to be read.
      if (l.fit == render::LabelFit::IfRoom) l.background = pal::labelBackground;
      scene.labels.push_back(std::move(l));
    };
    if (style.radarMarkerPx > 0.0f) {
      for (const planner::Radar& r : f.radars) {
        addMarker(scene, r.position, MarkerShape::Triangle, style.radarMarkerPx,
                  pal::radarMarkerFill, pal::radarMarkerStroke);
        label(r.position, r.id, pal::radarMarkerStroke);
        drawn.radar = true;
      }
    }
    if (style.samMarkerPx > 0.0f) {
      for (const planner::SamSite& s : f.sams) {
        addMarker(scene, s.position, MarkerShape::Square, style.samMarkerPx, pal::samMarkerFill,
                  pal::samMarkerStroke);
        label(s.position, s.id, pal::samMarkerStroke);
        drawn.sam = true;
      }
    }
  }
}

void drawRoadmap(const planner::Planner& planner, const std::set<Layer>& hidden,
                 const DensityStyle& style, render::Scene& scene, FieldDrawn& drawn) {
  if (hidden.count(Layer::Voronoi)) return;
  const planner::VoronoiRoadmap& map = planner.roadmap();
  drawn.lethalEdgeDashed = style.lethalEdgesDashed;
  // Thinned edges are many (300,000 at 100,000 threats): one segment set per kind rather than a
  // polyline (and an allocation) per edge. The same pixels either way.
  const bool many = style.edgeWidthPx != pal::voronoiEdgeWidthPx;
  render::SegmentSet sets[2];
  // Lethal edges first, so safe corridors draw over them where they meet.
  for (int pass = 0; pass < 2; ++pass) {
    const bool lethalPass = pass == 0;
    if (lethalPass && !style.lethalEdges) continue;
    render::SegmentSet& set = sets[pass];
    set.color = lethalPass ? pal::lethalVoronoiEdge : pal::voronoiEdge;
    set.widthPx = lethalPass ? style.lethalEdgeWidthPx : style.edgeWidthPx;
    set.style = lethalPass && style.lethalEdgesDashed ? LineStyle::Dashed : LineStyle::Solid;
    if (many) {
      size_t n = 0;
      for (size_t i = 0; i < map.edges.size(); ++i)
        n += planner.edgeCosts()[i].lethal == lethalPass;
      set.endsKm.reserve(2 * n);
    }
    for (size_t i = 0; i < map.edges.size(); ++i) {
      if (planner.edgeCosts()[i].lethal != lethalPass) continue;
      (lethalPass ? drawn.lethalEdge : drawn.edge) = true;
      if (many) {
        set.endsKm.push_back(map.edgeStart(map.edges[i]));
        set.endsKm.push_back(map.edgeEnd(map.edges[i]));
        continue;
      }
      render::Polyline line;
      line.pointsKm = {map.edgeStart(map.edges[i]), map.edgeEnd(map.edges[i])};
      line.color = set.color;
      line.widthPx = set.widthPx;
      line.style = set.style;
      scene.polylines.push_back(std::move(line));
    }
    if (!set.endsKm.empty()) scene.segmentSets.push_back(std::move(set));
  }
}

void addFieldLegend(const FieldDrawn& d, std::vector<render::LegendEntry>& e) {
  auto line = [](Color c, float w, LineStyle s) { return render::LegendLine{c, w, s}; };
  auto mark = [](MarkerShape s, float size, Color f, Color st) {
    return render::LegendMarker{s, size, f, st, pal::markerStrokeWidthPx};
  };
  if (d.killZone || d.radar)
    e.push_back({"Radar, kill zone",
                 d.killZone
                     ? std::optional(render::LegendPatch{pal::killZoneFill, pal::killZoneStroke})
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
                 line(pal::lethalVoronoiEdge, 1.2f,
                      d.lethalEdgeDashed ? LineStyle::Dashed : LineStyle::Solid),
                 std::nullopt});
}

}  // namespace uav::figure

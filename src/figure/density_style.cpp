#include "figure/density_style.h"

#include <algorithm>
#include <cmath>

namespace uav::figure {
namespace {

namespace pal = render::palette;

bool inView(const render::ViewRect& v, const planner::Vec2& p) {
  return p.x() >= v.xMinKm && p.x() <= v.xMaxKm && p.y() >= v.yMinKm && p.y() <= v.yMaxKm;
}

}  // namespace

double estimatedPxPerKm(const render::ViewRect& v, int widthPx, int heightPx) {
  const double w = std::max(v.xMaxKm - v.xMinKm, 1e-12), h = std::max(v.yMaxKm - v.yMinKm, 1e-12);
  return std::min(0.85 * widthPx / w, 0.85 * heightPx / h);
}

ScreenDensity screenDensity(const planner::Planner& planner, const render::ViewRect& view,
                            int widthPx, int heightPx) {
  ScreenDensity d;
  const double scale = estimatedPxPerKm(view, widthPx, heightPx);
  d.plotAreaPx2 =
      std::max((view.xMaxKm - view.xMinKm) * (view.yMaxKm - view.yMinKm), 1e-12) * scale * scale;
  for (const planner::Radar& r : planner.field().radars)
    d.threatsInView += inView(view, r.position);
  for (const planner::SamSite& s : planner.field().sams)
    d.threatsInView += inView(view, s.position);
  const planner::VoronoiRoadmap& map = planner.roadmap();
  double km = 0.0;
  for (const auto& e : map.edges) {
    const planner::Vec2 a = map.edgeStart(e), b = map.edgeEnd(e);
    // An edge with an end in the view counts whole: a slight overestimate at the border only.
    if (inView(view, a) || inView(view, b)) km += (b - a).norm();
  }
  d.edgeLengthPx = km * scale;
  return d;
}

DensityStyle densityStyle(const ScreenDensity& d) {
  DensityStyle s;
  const double spacing =
      std::sqrt(d.plotAreaPx2 / static_cast<double>(std::max<size_t>(d.threatsInView, 1)));
  if (spacing < kCrowdedSpacingPx) {
    // Only the kill zones: markers, outlines, SAM ranges and ids would paint the field solid.
    s.unionFills = true;
    s.samRanges = false;
    s.outlineWidthPx = 0.0f;
    s.radarMarkerPx = s.samMarkerPx = 0.0f;
    s.labels = false;
    s.lethalEdges = false;
  } else if (spacing < kPaperSpacingPx) {
    // Sizes fall with the spacing, so that markers cover the same share of the plot, down to
    // 45 % of the paper's at the crowded end (4 px, still a triangle); outlines as much fainter.
    const float k = static_cast<float>(std::max(spacing / kPaperSpacingPx, 0.45));
    s.unionFills = true;
    s.outlineWidthPx = pal::killZoneStrokeWidthPx * k;
    s.radarMarkerPx = pal::radarMarkerSizePx * k;
    s.samMarkerPx = pal::samMarkerSizePx * k;
    s.labelFit = render::LabelFit::IfRoom;
  }
  const double ink = d.edgeLengthPx * pal::voronoiEdgeWidthPx / d.plotAreaPx2;
  if (ink > kPaperEdgeInk) {
    // Below 1 px a width is drawn 1 px wide at that alpha: thinner is lighter, and the ink
    // stays at kPaperEdgeInk of the plot. Dashes on edges a few pixels long would read as noise.
    const float f = static_cast<float>(kPaperEdgeInk / ink);
    s.edgeWidthPx = std::max(pal::voronoiEdgeWidthPx * f, kFaintestEdgePx);
    s.lethalEdgeWidthPx = std::max(pal::lethalVoronoiEdgeWidthPx * f, kFaintestEdgePx);
    s.lethalEdgesDashed = false;
  }
  return s;
}

}  // namespace uav::figure

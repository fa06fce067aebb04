#include <algorithm>
#include <cmath>

#include "render/draw_items.h"

namespace uav::render {
namespace {

// How far past a segment's ends its anti-aliased stroke can reach, px.
float strokeReach(float widthPx) {
  return 0.5f * std::max(widthPx, 1.8f) + 1.5f;
}

bool intersects(const PixelRect& a, float x0, float y0, float x1, float y1) {
  return x1 >= a.x0 && x0 <= a.x1 && y1 >= a.y0 && y0 <= a.y1;
}

// A line's point in float pixels. Far-away points are clamped so float pixels stay exact near
// the plot; the segment direction survives because only points very far outside are moved.
PixelPoint clampedPixel(const PlotTransform& transform, const PointKm& p) {
  double x = 0.0;
  double y = 0.0;
  transform.toPixel(p.x(), p.y(), x, y);
  constexpr double kFar = 1e6;
  return PixelPoint{static_cast<float>(std::clamp(x, -kFar, kFar)),
                    static_cast<float>(std::clamp(y, -kFar, kFar))};
}

// Squared distance from p to segment ab, px^2.
double distanceSquaredToSegment(const PixelPoint& p, const PixelPoint& a, const PixelPoint& b) {
  const double abx = double(b.x) - a.x;
  const double aby = double(b.y) - a.y;
  const double apx = double(p.x) - a.x;
  const double apy = double(p.y) - a.y;
  const double ab2 = abx * abx + aby * aby;
  const double t = ab2 > 0.0 ? std::clamp((apx * abx + apy * aby) / ab2, 0.0, 1.0) : 0.0;
  const double dx = apx - t * abx;
  const double dy = apy - t * aby;
  return dx * dx + dy * dy;
}

// Indices of the points to keep so that every dropped point lies within `tolerancePx` of the
// chord that replaces it. A dense track (thousands of sub-pixel segments) becomes a few hundred
// segments that draw the same pixels. Runs are capped so the check stays cheap (O(n * run)).
std::vector<std::size_t> simplify(const std::vector<PixelPoint>& points, double tolerancePx) {
  constexpr std::size_t kMaxRun = 32;
  const double tolerance2 = tolerancePx * tolerancePx;
  std::vector<std::size_t> keep;
  const std::size_t n = points.size();
  keep.push_back(0);
  std::size_t anchor = 0;
  for (std::size_t j = 2; j < n; ++j) {
    bool fits = j - anchor <= kMaxRun;
    for (std::size_t k = anchor + 1; fits && k < j; ++k) {
      fits = distanceSquaredToSegment(points[k], points[anchor], points[j]) <= tolerance2;
    }
    if (!fits) {
      anchor = j - 1;
      keep.push_back(anchor);
    }
  }
  if (n > 1) keep.push_back(n - 1);
  return keep;
}

}  // namespace

void dashPattern(LineStyle style, float widthPx, float& onPx, float& periodPx) {
  const float w = std::max(widthPx, 1.0f);
  switch (style) {
    case LineStyle::Solid:
      onPx = 0.0f;
      periodPx = 0.0f;
      return;
    case LineStyle::Dashed:
      onPx = 5.0f + 3.0f * w;
      periodPx = onPx + 3.0f + 2.0f * w;
      return;
    case LineStyle::Dotted: {
      const float radius = std::max(0.5f * widthPx, 0.9f);
      onPx = 0.0f;
      periodPx = std::max(4.0f * radius + 1.0f, 3.5f);
      return;
    }
  }
}

void appendPolyline(LineBatch& batch, const std::vector<PixelPoint>& points,
                    const PixelRect& clip) {
  if (points.size() < 2) return;
  if (points.size() == 2) {
    // One segment (a Voronoi edge; dense roadmaps have hundreds of thousands): nothing to
    // simplify, so skip the work below. The same segment, arc lengths and bounds as it.
    const PixelPoint a = points[0];
    const PixelPoint b = points[1];
    const double dx = double(b.x) - a.x;
    const double dy = double(b.y) - a.y;
    const float total = static_cast<float>(0.0 + std::sqrt(dx * dx + dy * dy));
    const float reach = strokeReach(batch.widthPx);
    const float bx0 = std::min(a.x, b.x) - reach;
    const float by0 = std::min(a.y, b.y) - reach;
    const float bx1 = std::max(a.x, b.x) + reach;
    const float by1 = std::max(a.y, b.y) + reach;
    if (!intersects(clip, bx0, by0, bx1, by1)) return;
    batch.segments.push_back(SegmentInstance{a.x, a.y, b.x, b.y, 0.0f, total});
    batch.bounds.x0 = std::min(batch.bounds.x0, bx0);
    batch.bounds.y0 = std::min(batch.bounds.y0, by0);
    batch.bounds.x1 = std::max(batch.bounds.x1, bx1);
    batch.bounds.y1 = std::max(batch.bounds.y1, by1);
    return;
  }
  // Arc length at every input point, so dashes keep their phase through the simplification.
  std::vector<double> arc(points.size(), 0.0);
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double dx = double(points[i].x) - points[i - 1].x;
    const double dy = double(points[i].y) - points[i - 1].y;
    arc[i] = arc[i - 1] + std::sqrt(dx * dx + dy * dy);
  }
  const float total = static_cast<float>(arc.back());
  const float reach = strokeReach(batch.widthPx);
  const std::vector<std::size_t> keep = simplify(points, kSimplifyTolerancePx);
  for (std::size_t i = 1; i < keep.size(); ++i) {
    const PixelPoint a = points[keep[i - 1]];
    const PixelPoint b = points[keep[i]];
    const float bx0 = std::min(a.x, b.x) - reach;
    const float by0 = std::min(a.y, b.y) - reach;
    const float bx1 = std::max(a.x, b.x) + reach;
    const float by1 = std::max(a.y, b.y) + reach;
    if (!intersects(clip, bx0, by0, bx1, by1)) continue;
    batch.segments.push_back(
        SegmentInstance{a.x, a.y, b.x, b.y, static_cast<float>(arc[keep[i - 1]]), total});
    batch.bounds.x0 = std::min(batch.bounds.x0, bx0);
    batch.bounds.y0 = std::min(batch.bounds.y0, by0);
    batch.bounds.x1 = std::max(batch.bounds.x1, bx1);
    batch.bounds.y1 = std::max(batch.bounds.y1, by1);
  }
}

MarkerInstance markerInstance(PixelPoint at, MarkerShape shape, float sizePx, const Color& fill,
                              const Color& stroke, float strokeWidthPx, double rotationRad) {
  MarkerInstance m;
  m.x = at.x;
  m.y = at.y;
  m.size = sizePx;
  m.strokeWidth = strokeWidthPx;
  m.rotation = static_cast<float>(rotationRad);
  m.shape = static_cast<float>(static_cast<int>(shape));
  m.fill = fill;
  m.stroke = stroke;
  return m;
}

SceneGeometry buildSceneGeometry(const Scene& scene, const PlotTransform& transform) {
  SceneGeometry geometry;
  const PixelRect& clip = transform.plotArea();
  const double scale = transform.pxPerKm();

  for (const DiscUnion& u : scene.discUnions) {
    if (u.fill.invisible()) continue;
    DiscBatch batch;
    batch.fill = u.fill;
    batch.discs.reserve(u.discs.size());
    for (const Disc& d : u.discs) {
      const double radius = d.radiusKm * scale;
      if (!(radius > 0.0) || !std::isfinite(radius)) continue;
      double x = 0.0;
      double y = 0.0;
      transform.toPixel(d.centreKm.x(), d.centreKm.y(), x, y);
      const double reach = std::max(radius, 0.5) + 2.0;
      if (x + reach < clip.x0 || x - reach > clip.x1 || y + reach < clip.y0 || y - reach > clip.y1)
        continue;
      batch.discs.push_back(
          DiscInstance{static_cast<float>(x), static_cast<float>(y), static_cast<float>(radius)});
    }
    if (!batch.discs.empty()) geometry.discUnions.push_back(std::move(batch));
  }

  for (const Circle& c : scene.circles) {
    const double radius = c.radiusKm * scale;
    if (!(radius > 0.0) || !std::isfinite(radius)) continue;
    if (c.fill.invisible() && (c.stroke.invisible() || c.strokeWidthPx <= 0.0f)) continue;
    double x = 0.0;
    double y = 0.0;
    transform.toPixel(c.centreKm.x(), c.centreKm.y(), x, y);
    const double reach = radius + c.strokeWidthPx + 2.0;
    if (x + reach < clip.x0 || x - reach > clip.x1 || y + reach < clip.y0 || y - reach > clip.y1) {
      continue;
    }
    CircleInstance instance;
    instance.centreX = static_cast<float>(x);
    instance.centreY = static_cast<float>(y);
    instance.radius = static_cast<float>(radius);
    instance.strokeWidth = c.stroke.invisible() ? 0.0f : std::max(c.strokeWidthPx, 0.0f);
    instance.fill = c.fill;
    instance.stroke = c.stroke;
    if (c.dashedStroke)
      dashPattern(LineStyle::Dashed, c.strokeWidthPx, instance.dashOn, instance.dashPeriod);
    geometry.circles.push_back(instance);
  }

  // Segment sets before the polylines, one batch each: as their segments drawn as two-point
  // polylines would batch.
  std::vector<PixelPoint> pixels;
  for (const SegmentSet& set : scene.segmentSets) {
    if (set.endsKm.size() < 2 || set.color.invisible() || !(set.widthPx > 0.0f)) continue;
    LineBatch batch;
    batch.color = set.color;
    batch.widthPx = set.widthPx;
    batch.style = set.style;
    batch.segments.reserve(set.endsKm.size() / 2);
    for (size_t k = 0; k + 1 < set.endsKm.size(); k += 2) {
      pixels.clear();
      for (const PointKm& p : {set.endsKm[k], set.endsKm[k + 1]})
        pixels.push_back(clampedPixel(transform, p));
      appendPolyline(batch, pixels, clip);
    }
    if (!batch.segments.empty()) geometry.lineBatches.push_back(std::move(batch));
  }
  for (const Polyline& line : scene.polylines) {
    if (line.pointsKm.size() < 2 || line.color.invisible() || !(line.widthPx > 0.0f)) continue;
    if (geometry.lineBatches.empty() ||
        !geometry.lineBatches.back().sameStroke(line.color, line.widthPx, line.style)) {
      LineBatch batch;
      batch.color = line.color;
      batch.widthPx = line.widthPx;
      batch.style = line.style;
      geometry.lineBatches.push_back(std::move(batch));
    }
    pixels.clear();
    for (const PointKm& p : line.pointsKm) pixels.push_back(clampedPixel(transform, p));
    appendPolyline(geometry.lineBatches.back(), pixels, clip);
  }
  std::erase_if(geometry.lineBatches, [](const LineBatch& b) { return b.segments.empty(); });

  for (const Marker& m : scene.markers) {
    const PixelPoint at = transform.toPixel(m.positionKm);
    const float reach = m.sizePx + m.strokeWidthPx + 2.0f;
    if (at.x + reach < clip.x0 || at.x - reach > clip.x1 || at.y + reach < clip.y0 ||
        at.y - reach > clip.y1) {
      continue;
    }
    geometry.markers.push_back(markerInstance(at, m.shape, m.sizePx, m.fill, m.stroke,
                                              m.strokeWidthPx, m.headingRad.value_or(0.0)));
  }
  return geometry;
}

}  // namespace uav::render

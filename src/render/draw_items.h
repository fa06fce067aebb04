#pragma once

#include <vector>

#include "render/color.h"
#include "render/plot_layout.h"
#include "render/scene.h"

/// Pixel-space instance records the GL passes upload as they are. Pixels: origin top-left,
/// y down. Colours are straight RGBA.
namespace uav::render {

/// One disc: 14 floats, matching the circle shader's instance attributes.
struct CircleInstance {
  float centreX = 0.0f;      ///< px
  float centreY = 0.0f;      ///< px
  float radius = 0.0f;       ///< px
  float strokeWidth = 0.0f;  ///< px, 0 = no outline
  Color fill;
  Color stroke;
  float dashOn = 0.0f;      ///< dash length, px
  float dashPeriod = 0.0f;  ///< dash + gap, px; 0 = solid outline
};
static_assert(sizeof(CircleInstance) == 14 * sizeof(float));

/// One disc of a disc union: 3 floats, matching the disc union shader's instance attribute.
struct DiscInstance {
  float centreX = 0.0f;  ///< px
  float centreY = 0.0f;  ///< px
  float radius = 0.0f;   ///< px
};
static_assert(sizeof(DiscInstance) == 3 * sizeof(float));

/// The discs of one DiscUnion, filled as one layer.
struct DiscBatch {
  Color fill;
  std::vector<DiscInstance> discs;
};

/// One polyline segment: 6 floats, matching the line shader's instance attributes.
struct SegmentInstance {
  float x0 = 0.0f;  ///< start, px
  float y0 = 0.0f;
  float x1 = 0.0f;  ///< end, px
  float y1 = 0.0f;
  float s0 = 0.0f;      ///< arc length of the polyline at the start, px (dash phase)
  float sTotal = 0.0f;  ///< arc length of the whole polyline, px (dashes stop there)
};
static_assert(sizeof(SegmentInstance) == 6 * sizeof(float));

/// Segments of consecutive polylines that share one stroke; drawn as one coverage layer, so
/// joints and overlaps within the batch are never blended twice.
struct LineBatch {
  Color color;
  float widthPx = 1.0f;
  LineStyle style = LineStyle::Solid;
  std::vector<SegmentInstance> segments;
  PixelRect bounds{1e30f, 1e30f, -1e30f, -1e30f};  ///< pixels the batch may touch

  bool sameStroke(const Color& c, float w, LineStyle s) const {
    return color == c && widthPx == w && style == s;
  }
};

/// One marker: 14 floats, matching the marker shader's instance attributes.
struct MarkerInstance {
  float x = 0.0f;  ///< centre, px
  float y = 0.0f;
  float size = 0.0f;         ///< px
  float strokeWidth = 0.0f;  ///< px
  float rotation = 0.0f;     ///< rad, counter-clockwise on screen (world sense)
  float shape = 0.0f;        ///< MarkerShape as a float
  Color fill;
  Color stroke;
};
static_assert(sizeof(MarkerInstance) == 14 * sizeof(float));

/// Everything the GL passes draw for the plot, in draw order.
struct SceneGeometry {
  std::vector<DiscBatch> discUnions;
  std::vector<CircleInstance> circles;
  std::vector<LineBatch> lineBatches;
  std::vector<MarkerInstance> markers;
};

/// Dash length and period (px) for a stroke of `widthPx`; period 0 for solid.
void dashPattern(LineStyle style, float widthPx, float& onPx, float& periodPx);

/// Points closer than this (px) to the chord that replaces them are dropped from polylines.
inline constexpr double kSimplifyTolerancePx = 0.03;

/// Appends a pixel-space polyline to `batch`: points within kSimplifyTolerancePx of a chord are
/// merged into it (dense tracks draw the same pixels with far fewer segments), and segments
/// wholly outside `clip` are dropped but still advance the dash phase.
void appendPolyline(LineBatch& batch, const std::vector<PixelPoint>& points, const PixelRect& clip);

/// A marker instance at pixel position `at`.
MarkerInstance markerInstance(PixelPoint at, MarkerShape shape, float sizePx, const Color& fill,
                              const Color& stroke, float strokeWidthPx, double rotationRad);

/// Converts the scene's disc unions, circles, polylines and markers to pixel space, dropping what
/// lies wholly outside the plot area and batching consecutive polylines with the same stroke.
SceneGeometry buildSceneGeometry(const Scene& scene, const PlotTransform& transform);

}  // namespace uav::render

#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "render/color.h"
#include "render/palette.h"

/// What to draw, as plain data in km world coordinates (x right, y up). Filling a Scene has no
/// side effects and needs no GL; FigureRenderer turns it into pixels.
///
/// Draw order: the heat map, disc unions, circles, segment sets, polylines (in the order given),
/// markers, labels, then the axes frame and ticks, colour bar, legend, title, HUD. Within each
/// list, later items are drawn over earlier ones.
namespace uav::render {

/// A point in world coordinates, km.
using PointKm = Eigen::Vector2d;

/// How a stroke is patterned along its length. Dash and dot spacing scale with the width.
enum class LineStyle { Solid, Dashed, Dotted };

/// A filled and stroked disc, e.g. a kill zone.
struct Circle {
  PointKm centreKm{0.0, 0.0};              ///< centre, km
  double radiusKm = 1.0;                   ///< radius, km
  Color fill = palette::killZoneFill;      ///< interior; alpha 0 for none
  Color stroke = palette::killZoneStroke;  ///< outline, centred on the radius; alpha 0 for none
  float strokeWidthPx = palette::killZoneStrokeWidthPx;  ///< outline width, px
  bool dashedStroke = false;                             ///< dashed outline instead of solid
};

/// One disc of a DiscUnion.
struct Disc {
  PointKm centreKm{0.0, 0.0};  ///< km
  double radiusKm = 1.0;       ///< km
};

/// Many discs filled as one translucent layer: their union is blended once with `fill`, so
/// the layer is no darker where discs overlap (thousands of kill zones read as one zone). No
/// outline: draw Circles with a transparent fill over it for that.
struct DiscUnion {
  std::vector<Disc> discs;
  Color fill = palette::killZoneFill;
};

/// An open polyline, e.g. a Voronoi edge or a track.
struct Polyline {
  std::vector<PointKm> pointsKm;  ///< vertices in order, km; fewer than 2 draws nothing
  Color color = palette::voronoiEdge;
  float widthPx = 1.0f;  ///< stroke width, px; below 1 px is drawn 1 px wide and fainter
  LineStyle style = LineStyle::Solid;
  /// LabelFit::IfRoom labels keep off it (a track: the figure's story, never hidden by text).
  bool labelsKeepOff = false;
};

/// Many separate straight segments of one stroke, e.g. the edges of a dense Voronoi roadmap:
/// drawn as two-point Polylines of that stroke would be, without a vector for each segment.
/// Dashes start afresh on each segment.
struct SegmentSet {
  std::vector<PointKm> endsKm;  ///< segment k runs from endsKm[2k] to endsKm[2k + 1], km
  Color color = palette::voronoiEdge;
  float widthPx = 1.0f;  ///< as Polyline::widthPx
  LineStyle style = LineStyle::Solid;
};

/// Marker shapes. Aircraft points along its heading; the others are symmetric.
enum class MarkerShape { Diamond, Triangle, Square, Circle, Cross, X, Aircraft, Star };

/// A marker of a fixed pixel size at a world position, e.g. a target or the UAV.
struct Marker {
  PointKm positionKm{0.0, 0.0};  ///< centre, km
  MarkerShape shape = MarkerShape::Diamond;
  float sizePx = 10.0f;                  ///< overall width of the shape, px
  Color fill = palette::targetFill;      ///< interior (Cross and X have none); alpha 0 for none
  Color stroke = palette::targetStroke;  ///< outline (the whole shape for Cross and X)
  float strokeWidthPx = palette::markerStrokeWidthPx;  ///< outline width, px
  /// Rotation, rad, 0 = +x axis, counter-clockwise (world y up). Unset: Aircraft points +x,
  /// other shapes upright.
  std::optional<double> headingRad;
};

/// Horizontal placement of a label relative to its anchor.
enum class HAlign { Left, Center, Right };
/// Vertical placement of a label relative to its anchor.
enum class VAlign { Top, Middle, Bottom };

/// Whether a label is always drawn, or only where it fits.
enum class LabelFit {
  Always,  ///< drawn wherever it falls (clipped to the plot area)
  IfRoom   ///< drawn only inside the plot, clear of every label drawn before it, the markers,
           ///< the tracks (Polyline::labelsKeepOff), the legend and the HUD, and while fewer
           ///< than Scene::maxFittedLabels such labels are drawn (render/label_placement.h)
};

/// A text label anchored at a world position, e.g. a threat name.
struct Label {
  PointKm anchorKm{0.0, 0.0};  ///< anchor, km
  std::string text;            ///< UTF-8; may contain '\n'
  float offsetXPx = 0.0f;      ///< shift right, px
  float offsetYPx = 0.0f;      ///< shift up, px (world sense: + is up)
  HAlign hAlign = HAlign::Left;
  VAlign vAlign = VAlign::Bottom;  ///< Bottom: the text sits above the anchor
  Color color = palette::text;
  Color background = Color{1.0f, 1.0f, 1.0f, 0.0f};  ///< box behind the text; alpha 0 = none
  LabelFit fit = LabelFit::Always;
};

/// A line sample in a legend entry.
struct LegendLine {
  Color color = palette::initialTrack;
  float widthPx = 1.0f;
  LineStyle style = LineStyle::Solid;
};

/// A marker sample in a legend entry (drawn at the sample's centre, over any line sample).
struct LegendMarker {
  MarkerShape shape = MarkerShape::Diamond;
  float sizePx = 10.0f;
  Color fill = palette::targetFill;
  Color stroke = palette::targetStroke;
  float strokeWidthPx = palette::markerStrokeWidthPx;
};

/// A filled-box sample in a legend entry, e.g. for kill zones.
struct LegendPatch {
  Color fill = palette::killZoneFill;
  Color stroke = palette::killZoneStroke;
};

/// One legend row: a sample (patch, line and/or marker) and its text.
struct LegendEntry {
  std::string label;
  std::optional<LegendPatch> patch;
  std::optional<LegendLine> line;
  std::optional<LegendMarker> marker;
};

/// Which corner of the plot area the legend box sits in (inside the axes).
enum class LegendPosition { NorthEast, NorthWest, SouthEast, SouthWest };

/// The legend box, inside the axes. Hidden when there are no entries, or when the box would not
/// fit inside the plot area (tiny figures).
struct Legend {
  std::vector<LegendEntry> entries;
  LegendPosition position = LegendPosition::NorthEast;
};

/// The world rectangle shown, km. Shown with a 1:1 aspect ratio (circles stay round): the plot
/// area is the largest rectangle of this shape that fits the figure inside its margins.
struct ViewRect {
  double xMinKm = 0.0;
  double yMinKm = 0.0;
  double xMaxKm = 100.0;
  double yMaxKm = 100.0;
};

/// A tick of a colour bar: a value on the heat map's scale and its text.
struct ColorBarTick {
  float value = 0.0f;
  std::string label;
};

/// A scalar field drawn under everything else in the plot area, colour-mapped (magma, from
/// `low` to `high`; values outside are clamped), interpolated linearly between cell centres,
/// with a colour bar (its ticks and title) in the right margin.
struct HeatMap {
  int columns = 0;                  ///< cells along x
  int rows = 0;                     ///< cells along y
  std::vector<float> values;        ///< columns x rows, row-major, row 0 at yMinKm (the bottom)
  ViewRect extentKm;                ///< the rectangle the cells tile, km
  float low = 0.0f;                 ///< value at the bottom of the colour map
  float high = 1.0f;                ///< value at the top
  std::vector<ColorBarTick> ticks;  ///< on the colour bar, within [low, high]
  std::string title;                ///< beside the colour bar, read bottom to top
};

/// Axes box, ticks and labels.
struct AxisSettings {
  bool show = true;               ///< axes frame, ticks, tick labels and axis labels
  std::string xLabel = "x (km)";  ///< below the plot
  std::string yLabel = "y (km)";  ///< left of the plot, rotated
  double tickStepKm = 0.0;        ///< 0 = automatic 1/2/5 x 10^k step
  int targetTickCount = 6;        ///< automatic step aims at about this many intervals
  bool showGrid = false;          ///< light grid lines at the ticks
};

/// One HUD row: a key and its value, e.g. {"t", "12.5 s"}.
struct HudRow {
  std::string key;
  std::string value;
};

/// Heads-up panel in a corner of the plot area (top-left unless the scene says otherwise).
struct Hud {
  bool show = false;
  std::vector<HudRow> rows;
  LegendPosition corner = LegendPosition::NorthWest;  ///< which corner of the plot it sits in
};

/// Everything one figure shows.
struct Scene {
  ViewRect view;
  AxisSettings axes;
  std::string title;  ///< above the plot; empty = none
  Color background = palette::background;

  std::optional<HeatMap> heat;  ///< under everything in the plot area; none by default
  std::vector<DiscUnion> discUnions;
  std::vector<Circle> circles;
  std::vector<SegmentSet> segmentSets;
  std::vector<Polyline> polylines;
  std::vector<Marker> markers;
  std::vector<Label> labels;
  /// At most this many LabelFit::IfRoom labels are drawn (the first that fit, in order): more
  /// would not be read.
  size_t maxFittedLabels = 60;
  Legend legend;
  Hud hud;
};

}  // namespace uav::render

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
/// Draw order: circles, polylines (in the order given), markers, labels, then the axes frame and
/// ticks, legend, title, HUD. Within each list, later items are drawn over earlier ones.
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

/// An open polyline, e.g. a Voronoi edge or a track.
struct Polyline {
  std::vector<PointKm> pointsKm;  ///< vertices in order, km; fewer than 2 draws nothing
  Color color = palette::voronoiEdge;
  float widthPx = 1.0f;  ///< stroke width, px; below 1 px is drawn 1 px wide and fainter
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

  std::vector<Circle> circles;
  std::vector<Polyline> polylines;
  std::vector<Marker> markers;
  std::vector<Label> labels;
  Legend legend;
  Hud hud;
};

}  // namespace uav::render

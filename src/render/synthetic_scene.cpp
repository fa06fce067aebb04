#include "render/synthetic_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "render/palette.h"

namespace uav::render {
namespace {

// Small integer generator: identical sequences everywhere (no std:: distributions, whose
// output is implementation-defined).
class Lcg {
 public:
  explicit Lcg(std::uint32_t seed) : state_(seed * 2654435761u + 1u) {}
  double uniform(double lo, double hi) {
    state_ = state_ * 1664525u + 1013904223u;
    return lo + (hi - lo) * static_cast<double>(state_ >> 8) / 16777216.0;
  }

 private:
  std::uint32_t state_;
};

// A smooth track from `from` to `to` bending by `bendKm` sideways, `n` points.
std::vector<PointKm> track(const PointKm& from, const PointKm& to, double bendKm, double wiggleKm,
                           int n) {
  std::vector<PointKm> points;
  const PointKm d = to - from;
  const PointKm normal = PointKm(-d.y(), d.x()).normalized();
  for (int i = 0; i < n; ++i) {
    const double t = n > 1 ? double(i) / double(n - 1) : 0.0;
    const double side =
        bendKm * std::sin(std::numbers::pi * t) + wiggleKm * std::sin(5.0 * std::numbers::pi * t);
    points.push_back(from + t * d + side * normal);
  }
  return points;
}

}  // namespace

Scene syntheticFigureScene(const SyntheticSceneSpec& spec) {
  Scene scene;
  scene.view = ViewRect{0.0, 0.0, 100.0, 100.0};
  scene.title = "Replanning after a target move";
  Lcg rng(spec.seed);

  // Kill zones: a fixed pleasant layout first, then random ones.
  const double fixed[][3] = {{30, 34, 10}, {54, 58, 11}, {64, 20, 8},
                             {20, 68, 8},  {40, 10, 6},  {86, 48, 6}};
  for (int i = 0; i < spec.circles; ++i) {
    Circle c;
    if (i < 6) {
      c.centreKm = PointKm(fixed[i][0], fixed[i][1]);
      c.radiusKm = fixed[i][2];
    } else {
      c.centreKm = PointKm(rng.uniform(8, 92), rng.uniform(8, 92));
      c.radiusKm = rng.uniform(4, 10);
    }
    if (i % 3 == 2) {
      c.fill = palette::samFill;
      c.stroke = palette::samStroke;
      c.dashedStroke = true;
    }
    scene.circles.push_back(c);
    Marker site;
    site.positionKm = c.centreKm;
    site.shape = i % 3 == 2 ? MarkerShape::Square : MarkerShape::Triangle;
    site.sizePx = i % 3 == 2 ? palette::samMarkerSizePx : palette::radarMarkerSizePx;
    site.fill = i % 3 == 2 ? palette::samMarkerFill : palette::radarMarkerFill;
    site.stroke = i % 3 == 2 ? palette::samMarkerStroke : palette::radarMarkerStroke;
    scene.markers.push_back(site);
  }

  // Roadmap edges between jittered grid nodes.
  for (int i = 0; i < spec.edges; ++i) {
    const double x = rng.uniform(2, 98);
    const double y = rng.uniform(2, 98);
    const double angle = rng.uniform(0, 2 * std::numbers::pi);
    const double length = rng.uniform(6, 18);
    Polyline edge;
    edge.pointsKm = {PointKm(x, y),
                     PointKm(x + length * std::cos(angle), y + length * std::sin(angle))};
    if (i % 5 == 4) {
      edge.color = palette::lethalVoronoiEdge;
      edge.widthPx = palette::lethalVoronoiEdgeWidthPx;
      edge.style = LineStyle::Dashed;
    } else {
      edge.color = palette::voronoiEdge;
      edge.widthPx = palette::voronoiEdgeWidthPx;
    }
    scene.polylines.push_back(edge);
  }

  const PointKm start(6, 6);
  const PointKm oldTarget(92, 32);
  const PointKm newTarget(84, 10);
  Polyline initial;
  initial.pointsKm = track(start, oldTarget, 8.0, 1.0, std::max(spec.trackPoints, 2));
  initial.color = palette::initialTrack;
  initial.widthPx = palette::plannedWidthPx;
  scene.polylines.push_back(initial);
  // The UAV flew the first 45% of the initial plan, then replanned towards the moved target.
  const std::size_t replanIndex = (initial.pointsKm.size() - 1) * 45 / 100;
  const PointKm replanAt = initial.pointsKm[replanIndex];
  Polyline flown;
  flown.pointsKm.assign(initial.pointsKm.begin(),
                        initial.pointsKm.begin() + static_cast<std::ptrdiff_t>(replanIndex) + 1);
  flown.color = palette::initialTrack;
  flown.widthPx = palette::flownWidthPx;
  scene.polylines.push_back(flown);
  Polyline replanned;
  replanned.pointsKm = track(replanAt, newTarget, -12.0, 0.8, std::max(spec.trackPoints, 2));
  replanned.color = palette::replannedTrack;
  replanned.widthPx = palette::plannedWidthPx;
  scene.polylines.push_back(replanned);
  Polyline move;
  move.pointsKm = {oldTarget, newTarget};
  move.color = palette::targetMove;
  move.widthPx = palette::targetMoveWidthPx;
  move.style = LineStyle::Dotted;
  scene.polylines.push_back(move);

  Marker old;
  old.positionKm = oldTarget;
  old.shape = MarkerShape::Diamond;
  old.sizePx = palette::targetSizePx;
  old.fill = palette::fadedTargetFill;
  old.stroke = palette::fadedTargetStroke;
  scene.markers.push_back(old);
  Marker target = old;
  target.positionKm = newTarget;
  target.fill = palette::targetFill;
  target.stroke = palette::targetStroke;
  scene.markers.push_back(target);
  Marker startMark;
  startMark.positionKm = start;
  startMark.shape = MarkerShape::Square;
  startMark.sizePx = palette::startSizePx;
  startMark.fill = palette::startFill;
  startMark.stroke = palette::startFill;
  scene.markers.push_back(startMark);
  Marker uav;
  uav.positionKm = replanAt;
  uav.shape = MarkerShape::Aircraft;
  uav.sizePx = palette::uavSizePx;
  uav.fill = palette::uavFill;
  uav.stroke = palette::uavStroke;
  const PointKm heading = replanned.pointsKm[1] - replanned.pointsKm[0];
  uav.headingRad = std::atan2(heading.y(), heading.x());
  scene.markers.push_back(uav);

  Label startLabel;
  startLabel.anchorKm = start;
  startLabel.text = "Start";
  startLabel.offsetXPx = 8;
  startLabel.offsetYPx = 2;
  scene.labels.push_back(startLabel);
  Label targetLabel;
  targetLabel.anchorKm = newTarget;
  targetLabel.text = "Target";
  targetLabel.hAlign = HAlign::Center;
  targetLabel.offsetYPx = 8;
  targetLabel.vAlign = VAlign::Bottom;
  scene.labels.push_back(targetLabel);

  scene.legend.entries = {
      {"Kill zone", LegendPatch{palette::killZoneFill, palette::killZoneStroke}, {}, {}},
      {"Voronoi edge", {}, LegendLine{palette::voronoiEdge, palette::voronoiEdgeWidthPx}, {}},
      {"Lethal edge",
       {},
       LegendLine{palette::lethalVoronoiEdge, palette::lethalVoronoiEdgeWidthPx, LineStyle::Dashed},
       {}},
      {"Initial path", {}, LegendLine{palette::initialTrack, palette::plannedWidthPx}, {}},
      {"Replanned path", {}, LegendLine{palette::replannedTrack, palette::plannedWidthPx}, {}},
      {"Target",
       {},
       {},
       LegendMarker{MarkerShape::Diamond, palette::targetSizePx, palette::targetFill,
                    palette::targetStroke}},
      {"Target move",
       {},
       LegendLine{palette::targetMove, palette::targetMoveWidthPx, LineStyle::Dotted},
       {}},
      {"UAV",
       {},
       {},
       LegendMarker{MarkerShape::Aircraft, palette::uavSizePx, palette::uavFill,
                    palette::uavStroke}},
  };

  scene.hud.show = spec.hud;
  char position[64];
  std::snprintf(position, sizeof(position), "(%.1f, %.1f) km", replanAt.x(), replanAt.y());
  char headingText[32];
  std::snprintf(headingText, sizeof(headingText), "%.1f deg",
                *uav.headingRad * 180.0 / std::numbers::pi);
  scene.hud.rows = {{"t", "412.0 s"},
                    {"UAV", position},
                    {"heading", headingText},
                    {"replans", "1"},
                    {"path left", "71.4 km"}};
  return scene;
}

}  // namespace uav::render

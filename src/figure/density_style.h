#pragma once
/// How the threat field is drawn at a given density on screen: paper-scale fields (tens of
/// threats) exactly as the paper's figures, dense fields with smaller markers, thinner and
/// lighter edges, labels only where they fit, and at the highest densities the kill zones alone,
/// as one translucent layer. A pure function of what is on screen, so a zoomed-in view of a
/// dense field reads like a paper figure again.
#include <cstddef>

#include "planner/planner.h"
#include "render/palette.h"
#include "render/scene.h"

namespace uav::figure {

/// What the style depends on: how crowded the plot would be drawn the paper's way.
struct ScreenDensity {
  size_t threatsInView = 0;   ///< radars and SAM sites inside the view
  double plotAreaPx2 = 1.0;   ///< the plot area, px^2 (estimated from the image size)
  double edgeLengthPx = 0.0;  ///< on-screen length of every Voronoi edge in the view, px
};

/// At and above this mean spacing between threats on screen (px) they are drawn as in the
/// paper: the paper's scenario has about 100 px at 512x512 and 45 px at 256x256.
inline constexpr double kPaperSpacingPx = 40.0;
/// Below this spacing (px) a marker would touch its neighbours' and a label would cover
/// several threats: only the kill zones are drawn, as one layer.
inline constexpr double kCrowdedSpacingPx = 10.0;
/// Up to this share of the plot inked by Voronoi edges (on-screen length x width / area) they
/// are drawn as in the paper (about 0.02 there); above it they get thinner and lighter so that
/// the ink stays at this share, however many there are.
inline constexpr double kPaperEdgeInk = 0.05;
/// Edges never get fainter than this width (px, drawn 1 px wide at this alpha).
inline constexpr float kFaintestEdgePx = 0.08f;

struct DensityStyle {
  /// Kill zones (and SAM ranges) as one DiscUnion each rather than one Circle each, so that
  /// overlapping discs do not darken.
  bool unionFills = false;
  bool samRanges = true;                                          ///< SAM range discs at all
  float outlineWidthPx = render::palette::killZoneStrokeWidthPx;  ///< circle outlines; 0 = none
  float radarMarkerPx = render::palette::radarMarkerSizePx;       ///< 0 = no radar markers
  float samMarkerPx = render::palette::samMarkerSizePx;           ///< 0 = no SAM markers
  bool labels = true;                                             ///< threat ids at all
  render::LabelFit labelFit = render::LabelFit::Always;
  float edgeWidthPx = render::palette::voronoiEdgeWidthPx;
  float lethalEdgeWidthPx = render::palette::lethalVoronoiEdgeWidthPx;
  bool lethalEdgesDashed = true;
  /// Edges through kill zones at all: when crowded they lie under the kill-zone layer, and the
  /// roadmap a reader can use is the safe edges.
  bool lethalEdges = true;

  friend bool operator==(const DensityStyle&, const DensityStyle&) = default;
};

/// The style for a density: DensityStyle{} (the paper's) when the threats are at least
/// kPaperSpacingPx apart on screen and the edges ink at most kPaperEdgeInk of the plot.
DensityStyle densityStyle(const ScreenDensity& density);

/// Pixels per km of a figure of the view at widthPx x heightPx, estimated as the plot takes
/// 85 % of the image's side (the renderer's margins at 512 to 1024 px).
double estimatedPxPerKm(const render::ViewRect& view, int widthPx, int heightPx);

/// The density of the planner's field and roadmap in `view` on a widthPx x heightPx figure.
ScreenDensity screenDensity(const planner::Planner& planner, const render::ViewRect& view,
                            int widthPx, int heightPx);

}  // namespace uav::figure

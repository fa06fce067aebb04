#pragma once
/// The threat field of a figure: kill zones, SAM ranges, threat markers and their labels, and the
/// Voronoi roadmap; with the legend rows for what was drawn, and the marks both figures place.
/// Shared by the mission figures and the comparison figure.
#include <set>
#include <vector>

#include "figure/density_style.h"
#include "figure/layers.h"
#include "planner/planner.h"
#include "render/scene.h"

namespace uav::figure {

/// What the field layers drew, so that the legend lists only that.
struct FieldDrawn {
  bool killZone = false, samRange = false, radar = false, sam = false;
  bool edge = false, lethalEdge = false;
  bool lethalEdgeDashed = true;  ///< as the lethal edges were drawn (solid when dense)
};

/// Kill zones and SAM ranges (layer Circles), radar and SAM markers (Threats) with their ids
/// (Labels), appended to the scene, as `style` says for the density on screen.
void drawThreats(const planner::ThreatField& field, const std::set<Layer>& hidden,
                 const DensityStyle& style, render::Scene& scene, FieldDrawn& drawn);

/// The planner's Voronoi edges (layer Voronoi), lethal ones first and dashed (solid and all
/// of them thinner and lighter when `style` says so).
void drawRoadmap(const planner::Planner& planner, const std::set<Layer>& hidden,
                 const DensityStyle& style, render::Scene& scene, FieldDrawn& drawn);

/// The legend rows of the field (kill zones, SAM sites, edges), in the figures' order.
void addFieldLegend(const FieldDrawn& drawn, std::vector<render::LegendEntry>& entries);

/// A label beside a point, as the figures place threat ids.
render::Label sideLabel(const planner::Vec2& p, const std::string& text, render::Color color);

/// Appends a marker (threats, targets, the start, hits) to the scene.
void addMarker(render::Scene& scene, const planner::Vec2& p, render::MarkerShape shape,
               float sizePx, render::Color fill, render::Color stroke);

/// A target's id, below and to the right of its marker, in the target colour.
render::Label targetLabel(const planner::Vec2& p, const std::string& id);

}  // namespace uav::figure

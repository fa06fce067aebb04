#include "figure/compare_scene.h"

#include <cstdio>

#include "figure/field_layers.h"
#include "figure/heat_layer.h"
#include "figure/overlay_placement.h"
#include "render/palette.h"

namespace uav::figure {
namespace {

namespace pal = render::palette;
using planner::Method;

struct MethodStyle {
  render::Color color;
  float widthPx;
  render::LineStyle style;
};

/// Colour, width and pattern of each method's path: told apart by all three, so that the
/// figure reads in grey print too.
MethodStyle styleOf(Method m) {
  switch (m) {
    case Method::Paper:
      return {pal::methodPaper, 2.0f, render::LineStyle::Dashed};
    case Method::Refined:
      return {pal::methodRefined, 2.8f, render::LineStyle::Solid};
    case Method::Grid:
      return {pal::methodGrid, 2.2f, render::LineStyle::Dotted};
    case Method::RrtStar:
      return {pal::methodRrtStar, 1.5f, render::LineStyle::Solid};
  }
  return {pal::text, 1.0f, render::LineStyle::Solid};
}

/// 12345.6 -> "12,345.6"; the legend's numbers, grouped for reading.
std::string grouped(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  const size_t dot = s.find('.');
  size_t end = dot == std::string::npos ? s.size() : dot;
  const size_t begin = s[0] == '-' ? 1 : 0;
  for (size_t i = end; i > begin + 3; i -= 3) s.insert(i - 3, ",");
  return s;
}

std::string legendText(const ComparedPlan& c, bool timings) {
  const std::string name(planner::toString(c.plan.method));
  if (!c.plan.found()) return name + ": " + std::string(planner::toString(c.plan.status));
  std::string text = name + ": J_fine " + grouped(c.plan.costFine->weighted(c.plan.k), 1) + ", " +
                     grouped(c.plan.length(), 0) + " km";
  if (timings) {
    char ms[32];
    std::snprintf(ms, sizeof ms, c.planningMs < 10.0 ? "%.2f ms" : "%.0f ms", c.planningMs);
    text += std::string(", ") + ms;
  }
  return text;
}

}  // namespace

render::Scene compareScene(const planner::Planner& planner, const std::string& scenarioName,
                           const planner::Vec2& start, const planner::Vec2& goal,
                           const std::string& targetId, const std::vector<ComparedPlan>& plans,
                           const CompareFigureOptions& o) {
  render::Scene scene;
  const planner::Rect& b = planner.field().battlefield;
  scene.view = {b.min.x(), b.min.y(), b.max.x(), b.max.y()};
  auto shown = [&](Layer l) { return !o.hidden.count(l); };
  scene.axes.show = shown(Layer::Axes);

  if (o.shown.count(Layer::Heat))
    scene.heat = radarHeatMap(planner, scene.view, o.widthPx, o.heightPx);
  const DensityStyle style =
      densityStyle(screenDensity(planner, scene.view, o.widthPx, o.heightPx));
  FieldDrawn field;
  drawThreats(planner.field(), o.hidden, style, scene, field);
  drawRoadmap(planner, o.hidden, style, scene, field);
  std::vector<render::LegendEntry> methods;
  // The refined path last, on top: it is the one a reader compares the others with.
  std::vector<const ComparedPlan*> order;
  for (const ComparedPlan& c : plans)
    if (c.plan.method != Method::Refined) order.push_back(&c);
  for (const ComparedPlan& c : plans)
    if (c.plan.method == Method::Refined) order.push_back(&c);
  for (const ComparedPlan* c : order) {
    const MethodStyle st = styleOf(c->plan.method);
    if (shown(Layer::Planned) && c->plan.found()) {
      render::Polyline line;
      line.pointsKm.assign(c->plan.path.begin(), c->plan.path.end());
      line.color = st.color;
      line.widthPx = st.widthPx;
      line.style = st.style;
      line.labelsKeepOff = true;
      scene.polylines.push_back(std::move(line));
    }
  }
  for (const ComparedPlan& c : plans) {  // the legend in the order asked for
    const MethodStyle st = styleOf(c.plan.method);
    methods.push_back({legendText(c, o.timings), std::nullopt,
                       render::LegendLine{st.color, st.widthPx, st.style}, std::nullopt});
  }

  const bool targets = shown(Layer::Targets);
  if (targets) {
    addMarker(scene, goal, render::MarkerShape::Diamond, pal::targetSizePx, pal::targetFill,
              pal::targetStroke);
    scene.labels.push_back(targetLabel(goal, targetId));
    addMarker(scene, start, render::MarkerShape::Square, pal::startSizePx, pal::startFill,
              pal::startFill);
  }
  if (shown(Layer::Title)) {
    char k[32];
    std::snprintf(k, sizeof k, "%.2f", planner.params().k);
    scene.title = !o.title.empty() ? o.title
                                   : scenarioName + ": " + targetId + " planned by " +
                                         std::to_string(plans.size()) + " methods, k = " + k;
  }
  if (shown(Layer::Legend)) {
    std::vector<render::LegendEntry>& e = scene.legend.entries;
    if (shown(Layer::Planned)) e.insert(e.end(), methods.begin(), methods.end());
    addFieldLegend(field, e);
    if (targets) {
      e.push_back(
          {"Target", std::nullopt, std::nullopt,
           render::LegendMarker{render::MarkerShape::Diamond, pal::targetSizePx, pal::targetFill,
                                pal::targetStroke, pal::markerStrokeWidthPx}});
      e.push_back({"Start", std::nullopt, std::nullopt,
                   render::LegendMarker{render::MarkerShape::Square, pal::startSizePx,
                                        pal::startFill, pal::startFill, pal::markerStrokeWidthPx}});
    }
  }
  placeOverlays(scene, o.widthPx, o.heightPx);
  return scene;
}

}  // namespace uav::figure

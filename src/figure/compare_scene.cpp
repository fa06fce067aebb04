#include "figure/compare_scene.h"

#include <cstdio>

#include "figure/field_layers.h"
#include "figure/heat_layer.h"
#include "figure/overlay_placement.h"
#include "planner/method_registry.h"
#include "render/palette.h"

namespace uav::figure {
namespace {

namespace pal = render::palette;

/// A method's path as the registry's row draws it (method_registry.h): the figure turns the
/// row's colour and pattern into the renderer's, which knows no method.
render::LegendLine lineOf(planner::Method m) {
  const planner::FigureStyle& f = m.entry().figure;
  const render::LineStyle pattern =
      f.line == planner::FigureStyle::Line::Dashed   ? render::LineStyle::Dashed
      : f.line == planner::FigureStyle::Line::Dotted ? render::LineStyle::Dotted
                                                     : render::LineStyle::Solid;
  return {render::Color::hex(f.rgb), f.widthPx, pattern};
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
  // The paths a registry row draws last (the refined one) on top: the ones a reader compares
  // the others with.
  std::vector<const ComparedPlan*> order;
  for (bool last : {false, true})
    for (const ComparedPlan& c : plans)
      if (c.plan.method.entry().figure.drawnLast == last) order.push_back(&c);
  for (const ComparedPlan* c : order) {
    const render::LegendLine st = lineOf(c->plan.method);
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
    methods.push_back(
        {legendText(c, o.timings), std::nullopt, lineOf(c.plan.method), std::nullopt});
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

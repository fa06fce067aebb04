#include "figure/team_scene.h"

#include <algorithm>
#include <cstdio>

#include "figure/field_layers.h"
#include "figure/overlay_placement.h"
#include "render/palette.h"
#include "sim/formatted.h"

namespace uav::figure {
namespace {

namespace pal = render::palette;
using render::Color;
using render::LegendEntry;
using render::LineStyle;
using render::MarkerShape;

render::Polyline line(Color c, float width, LineStyle style) {
  render::Polyline l;
  l.color = c;
  l.widthPx = width;
  l.style = style;
  l.labelsKeepOff = true;
  return l;
}

/// One UAV's planned paths (thin) and flown track (thick), solid while it flew an initial plan
/// of a leg, dashed while a replanned one.
void drawUav(const team::TeamUav& uav, Color color, const FigureOptions& o, render::Scene& scene,
             bool& drewReplanned) {
  const auto& replans = uav.recording.replans;
  if (!o.hidden.count(Layer::Planned)) {
    for (const sim::Replan& r : replans) {
      if (!r.plan.found()) continue;
      render::Polyline l =
          line(color, pal::plannedWidthPx, r.initialOfLeg ? LineStyle::Solid : LineStyle::Dashed);
      l.pointsKm.assign(r.plan.path.begin(), r.plan.path.end());
      scene.polylines.push_back(std::move(l));
      drewReplanned = drewReplanned || !r.initialOfLeg;
    }
  }
  if (o.hidden.count(Layer::Flown)) return;
  planner::Vec2 last = uav.spec.start;
  render::Polyline* run = nullptr;
  bool runReplanned = false;
  for (const sim::TrackSample& s : uav.recording.track) {
    const bool replanned = s.planId >= 0 && !replans[s.planId].initialOfLeg;
    if (run == nullptr || replanned != runReplanned) {
      scene.polylines.push_back(
          line(color, pal::flownWidthPx, replanned ? LineStyle::Dashed : LineStyle::Solid));
      run = &scene.polylines.back();
      run->pointsKm.push_back(last);
      runReplanned = replanned;
      drewReplanned = drewReplanned || replanned;
    }
    run->pointsKm.push_back(s.position);
    last = s.position;
  }
}

}  // namespace

Color teamUavColor(size_t index) {
  return pal::teamUav[index % std::size(pal::teamUav)];
}

render::Scene teamScene(const team::TeamWorld& w, const FigureOptions& o,
                        const TeamSceneOptions& team) {
  render::Scene scene;
  const planner::Rect& b = w.planner().field().battlefield;
  scene.view =
      team.view ? *team.view : render::ViewRect{b.min.x(), b.min.y(), b.max.x(), b.max.y()};
  const auto shown = [&](size_t u) { return !team.onlyUav || *team.onlyUav == u; };
  scene.axes.show = !o.hidden.count(Layer::Axes);
  const DensityStyle style =
      densityStyle(screenDensity(w.planner(), scene.view, o.widthPx, o.heightPx));
  FieldDrawn field;
  drawThreats(w.planner().field(), o.hidden, style, scene, field);
  drawRoadmap(w.planner(), o.hidden, style, scene, field);

  bool drewReplanned = false;
  for (size_t u = 0; u < w.uavs().size(); ++u)
    if (shown(u)) drawUav(w.uavs()[u], teamUavColor(u), o, scene, drewReplanned);

  // Targets, their moves, and who hit them.
  const bool targets = !o.hidden.count(Layer::Targets);
  bool drewMove = false, drewHit = false;
  for (size_t i = 0; i < w.targets().size(); ++i) {
    const team::TeamTarget& t = w.targets()[i];
    if (!t.present) continue;
    if (!o.hidden.count(Layer::Moves)) {
      for (const sim::TargetMoveRecord& m : w.recording().moves) {
        if (m.target != static_cast<int>(i)) continue;
        render::Polyline l = line(pal::targetMove, pal::targetMoveWidthPx, LineStyle::Dotted);
        l.pointsKm = {m.from, m.to};
        scene.polylines.push_back(std::move(l));
        addMarker(scene, m.from, MarkerShape::Diamond, pal::targetSizePx, pal::fadedTargetFill,
                  pal::fadedTargetStroke);
        drewMove = true;
      }
    }
    if (!targets) continue;
    addMarker(scene, t.position, MarkerShape::Diamond, pal::targetSizePx, pal::targetFill,
              pal::targetStroke);
    std::string text = w.targetSpecs()[i].id;
    if (!t.attackedBy.empty()) {
      text += " (";
      for (size_t k = 0; k < t.attackedBy.size(); ++k)
        text += (k ? ", " : "") + w.uavs()[t.attackedBy[k]].spec.id;
      text += ")";
    }
    render::Label label = targetLabel(t.position, text);
    if (t.position.x() > scene.view.xMinKm + 0.8 * (scene.view.xMaxKm - scene.view.xMinKm)) {
      // Near the right edge the text (longer with the UAVs' names) goes to the left.
      label.hAlign = render::HAlign::Right;
      label.offsetXPx = -label.offsetXPx;
    }
    scene.labels.push_back(label);
    if (t.hit) {
      addMarker(scene, t.position, MarkerShape::Star, pal::hitMarkSizePx, pal::hitMarkFill,
                pal::hitMarkStroke);
      drewHit = true;
    }
  }

  // Each UAV's start, where it is (or was lost), in its colour.
  bool drewLost = false;
  for (size_t u = 0; u < w.uavs().size(); ++u) {
    if (!shown(u)) continue;
    const team::TeamUav& uav = w.uavs()[u];
    const Color c = teamUavColor(u);
    if (targets) addMarker(scene, uav.spec.start, MarkerShape::Square, pal::startSizePx, c, c);
    if (o.hidden.count(Layer::Uav)) continue;
    if (uav.status == team::UavStatus::Flying) {
      if (std::isnan(uav.flight.heading)) continue;
      render::Marker m;
      m.positionKm = uav.flight.position;
      m.shape = MarkerShape::Aircraft;
      m.sizePx = pal::uavSizePx;
      m.fill = c;
      m.stroke = pal::uavStroke;
      m.headingRad = uav.flight.heading;
      scene.markers.push_back(m);
    } else if (uav.status != team::UavStatus::Done) {  // done: it left the field
      addMarker(scene, uav.flight.position, MarkerShape::X, pal::destroyedSizePx, c,
                pal::destroyedStroke);
      render::Label l =
          sideLabel(uav.flight.position, uav.spec.id + " " + std::string(toString(uav.status)),
                    pal::destroyedStroke);
      l.background = Color{1.0f, 1.0f, 1.0f, 0.8f};
      scene.labels.push_back(l);
      drewLost = true;
    }
  }

  if (!o.hidden.count(Layer::Title)) {
    const std::string who = team.onlyUav && *team.onlyUav < w.uavs().size()
                                ? w.uavs()[*team.onlyUav].spec.id + " of a team of "
                                : std::string("team of ");
    scene.title = o.title.empty()
                      ? w.scenario().name + ": " + who + std::to_string(w.uavs().size()) +
                            ", t = " + sim::formatted("%.0f s", w.time())
                      : o.title;
  }
  scene.hud.show = o.hud;
  if (o.hud) {
    auto row = [&](std::string k, std::string v) {
      scene.hud.rows.push_back({std::move(k), std::move(v)});
    };
    row("time", sim::formatted("%.0f s", w.time()));
    int hits = 0;
    for (const team::TeamTarget& t : w.targets()) hits += t.hit ? 1 : 0;
    row("hits", std::to_string(hits) + " of " + std::to_string(w.targets().size()));
    row("allocations", std::to_string(w.recording().allocations.size()));
    for (size_t u = 0; u < w.uavs().size(); ++u) {
      if (!shown(u)) continue;
      const team::TeamUav& uav = w.uavs()[u];
      std::string what = uav.status != team::UavStatus::Flying ? std::string(toString(uav.status))
                         : uav.route.empty()                   ? std::string("idle")
                                             : "to " + w.targetSpecs()[uav.route.front()].id;
      const size_t hits = uav.recording.hits.size();
      what += ", " + std::to_string(hits) + (hits == 1 ? " hit" : " hits");
      row(uav.spec.id, what);
    }
    if (w.done()) row("outcome", std::string(toString(w.outcome())));
  }

  if (!o.hidden.count(Layer::Legend)) {
    std::vector<LegendEntry>& e = scene.legend.entries;
    addFieldLegend(field, e);
    for (size_t u = 0; u < w.uavs().size(); ++u)
      if (shown(u))
        e.push_back({w.uavs()[u].spec.id, std::nullopt,
                     render::LegendLine{teamUavColor(u), pal::flownWidthPx, LineStyle::Solid},
                     std::nullopt});
    e.push_back({"Initial track", std::nullopt,
                 render::LegendLine{pal::teamNeutral, pal::flownWidthPx, LineStyle::Solid},
                 std::nullopt});
    if (drewReplanned)
      e.push_back({"Replanned track", std::nullopt,
                   render::LegendLine{pal::teamNeutral, pal::flownWidthPx, LineStyle::Dashed},
                   std::nullopt});
    if (targets)
      e.push_back({"Target (hit by)", std::nullopt, std::nullopt,
                   render::LegendMarker{MarkerShape::Diamond, pal::targetSizePx, pal::targetFill,
                                        pal::targetStroke, pal::markerStrokeWidthPx}});
    if (drewMove)
      e.push_back({"Target move", std::nullopt,
                   render::LegendLine{pal::targetMove, pal::targetMoveWidthPx, LineStyle::Dotted},
                   std::nullopt});
    if (drewHit)
      e.push_back({"Hit", std::nullopt, std::nullopt,
                   render::LegendMarker{MarkerShape::Star, pal::hitMarkSizePx, pal::hitMarkFill,
                                        pal::hitMarkStroke, pal::markerStrokeWidthPx}});
    if (drewLost)
      e.push_back({"UAV lost", std::nullopt, std::nullopt,
                   render::LegendMarker{MarkerShape::X, pal::destroyedSizePx, pal::uavStroke,
                                        pal::destroyedStroke, pal::markerStrokeWidthPx}});
  }
  placeOverlays(scene, o.widthPx, o.heightPx);
  return scene;
}

}  // namespace uav::figure

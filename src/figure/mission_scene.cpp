#include "figure/mission_scene.h"

#include <algorithm>
#include <array>
#include <cstdio>

#include "figure/field_layers.h"
#include "figure/heat_layer.h"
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
using render::PointKm;
using sim::Vec2;

/// Fills one Scene from the world, layer by layer, remembering what it drew for the legend.
class SceneBuilder {
 public:
  SceneBuilder(const sim::World& w, const FigureOptions& o) : w_(w), o_(o) {
    const planner::Rect& b = w.threats().battlefield;
    scene_.view = {b.min.x(), b.min.y(), b.max.x(), b.max.y()};
    scene_.axes.show = shown(Layer::Axes);
    style_ = densityStyle(screenDensity(w.planner(), scene_.view, o.widthPx, o.heightPx));
  }

  bool shown(Layer l) const { return !o_.hidden.count(l); }

  /// The radar cost density under everything, when asked for (`--show heat`).
  void heat() {
    if (o_.shown.count(Layer::Heat))
      scene_.heat = radarHeatMap(w_.planner(), scene_.view, o_.widthPx, o_.heightPx);
  }

  void threats() { drawThreats(w_.threats(), o_.hidden, style_, scene_, field_); }

  void roadmap() { drawRoadmap(w_.planner(), o_.hidden, style_, scene_, field_); }

  /// The planned paths of the given replans, thin: green for a leg's initial plan, red after.
  void planned(const std::vector<int>& ids) {
    if (!shown(Layer::Planned)) return;
    for (int id : ids) {
      const sim::Replan& r = w_.recording().replans[id];
      render::Polyline line;
      line.pointsKm.assign(r.plan.path.begin(), r.plan.path.end());
      line.color = r.initialOfLeg ? pal::initialTrack : pal::replannedTrack;
      line.widthPx = pal::plannedWidthPx;
      line.labelsKeepOff = true;
      scene_.polylines.push_back(std::move(line));
      (r.initialOfLeg ? drewInitial_ : drewReplanned_) = true;
    }
  }

  /// The flown track while flying the given plans, thick, coloured like the plan being flown.
  void flown(const std::vector<int>& ids, const Vec2& from) {
    if (!shown(Layer::Flown)) return;
    const auto& replans = w_.recording().replans;
    Vec2 last = from;
    int lastPlan = -1;
    render::Polyline* run = nullptr;
    for (const sim::TrackSample& s : w_.recording().track) {
      const bool inLeg = std::find(ids.begin(), ids.end(), s.planId) != ids.end();
      if (inLeg) {
        if (s.planId != lastPlan || run == nullptr) {
          render::Polyline line;
          const bool initial = replans[s.planId].initialOfLeg;
          line.color = initial ? pal::initialTrack : pal::replannedTrack;
          line.widthPx = pal::flownWidthPx;
          line.labelsKeepOff = true;
          line.pointsKm.push_back(last);
          scene_.polylines.push_back(std::move(line));
          run = &scene_.polylines.back();
          (initial ? drewInitial_ : drewReplanned_) = true;
          lastPlan = s.planId;
        }
        run->pointsKm.push_back(s.position);
      } else {
        run = nullptr;
        lastPlan = -1;
      }
      last = s.position;
    }
  }

  /// Targets (red diamonds), their discrete moves (green dotted, old places faded), hits.
  void targets(const std::vector<int>& which) {
    const auto& moves = w_.recording().moves;
    for (int t : which) {
      if (shown(Layer::Moves)) {
        for (const sim::TargetMoveRecord& m : moves) {
          if (m.target != t) continue;
          render::Polyline line;
          line.pointsKm = {m.from, m.to};
          line.color = pal::targetMove;
          line.widthPx = pal::targetMoveWidthPx;
          line.style = LineStyle::Dotted;
          line.labelsKeepOff = true;
          scene_.polylines.push_back(std::move(line));
          marker(m.from, MarkerShape::Diamond, pal::targetSizePx, pal::fadedTargetFill,
                 pal::fadedTargetStroke);
          drewMove_ = true;
        }
      }
      if (!shown(Layer::Targets)) continue;
      const sim::TargetState& s = w_.targets()[t];
      marker(s.position, MarkerShape::Diamond, pal::targetSizePx, pal::targetFill,
             pal::targetStroke);
      drewTarget_ = true;
      scene_.labels.push_back(targetLabel(s.position, w_.scenario().targets[t].id));
      if (s.hit) {
        marker(s.hitPosition, MarkerShape::Star, pal::hitMarkSizePx, pal::hitMarkFill,
               pal::hitMarkStroke);
        drewHit_ = true;
      }
    }
  }

  void startPoint(const Vec2& p) {
    if (!shown(Layer::Targets)) return;
    marker(p, MarkerShape::Square, pal::startSizePx, pal::startFill, pal::startFill);
    drewStart_ = true;
  }

  /// Where a pop-up radar destroyed the UAV: a black X over the aircraft, with the radar's id.
  void destruction() {
    const auto& d = w_.recording().destroyed;
    if (!d || !shown(Layer::Uav)) return;
    marker(d->position, MarkerShape::X, pal::destroyedSizePx, pal::uavStroke, pal::destroyedStroke);
    render::Label l = sideLabel(d->position, "destroyed by " + d->threat, pal::destroyedStroke);
    l.background = render::Color{1.0f, 1.0f, 1.0f, 0.8f};
    scene_.labels.push_back(l);
    drewDestroyed_ = true;
  }

  void uav() {
    if (!shown(Layer::Uav) || std::isnan(w_.uav().heading)) return;
    render::Marker m;
    m.positionKm = w_.uav().position;
    m.shape = MarkerShape::Aircraft;
    m.sizePx = pal::uavSizePx;
    m.fill = pal::uavFill;
    m.stroke = pal::uavStroke;
    m.headingRad = w_.uav().heading;
    scene_.markers.push_back(m);
    drewUav_ = true;
  }

  /// "NAME: WHAT", with the method named when it is not the paper's ("NAME (refined): WHAT").
  void title(const std::string& what) {
    if (!shown(Layer::Title)) return;
    const planner::Method m = w_.scenario().planner.method;
    const std::string name =
        w_.scenario().name +
        (m == planner::Method::Paper ? "" : " (" + std::string(planner::toString(m)) + ")");
    scene_.title = o_.title.empty() ? name + ": " + what : o_.title;
  }

  void hud() {
    scene_.hud.show = o_.hud;
    if (!o_.hud) return;
    auto row = [&](std::string k, std::string v) {
      scene_.hud.rows.push_back({std::move(k), std::move(v)});
    };
    row("time", sim::formatted("%.0f s", w_.time()));
    const int cur = w_.currentTarget();
    int hits = 0;
    for (const sim::TargetState& t : w_.targets()) hits += t.hit ? 1 : 0;
    row("target", cur < 0 ? std::string("none left") : w_.scenario().targets[cur].id);
    row("hits", std::to_string(hits) + " of " + std::to_string(w_.targets().size()));
    // The method is named for the others only: the paper's figures stay as they were.
    if (w_.scenario().planner.method != planner::Method::Paper)
      row("method", std::string(planner::toString(w_.scenario().planner.method)));
    row("k", sim::formatted("%.2f", w_.k()));
    int replanned = 0;
    for (const sim::Replan& r : w_.recording().replans)
      replanned += (!r.initialOfLeg && r.plan.found()) ? 1 : 0;
    row("replans", std::to_string(replanned));
    if (const sim::Replan* p = w_.activePlan()) {
      row("last plan", "#" + std::to_string(p->id) + " " + std::string(sim::toString(p->reason)));
      if (o_.hudTimings) row("planning", sim::formatted("%.2f ms", p->planningMs));
    }
    row("fuel", sim::formatted("%.0f km", w_.distanceFlown()));
    row("threat", sim::formatted("%.1f", w_.flownCost().radar + w_.flownCost().sam));
    if (w_.done()) row("outcome", std::string(sim::toString(w_.outcome())));
  }

  render::Scene take() {
    if (shown(Layer::Legend)) legend();
    placeOverlays(scene_, o_.widthPx, o_.heightPx);
    return std::move(scene_);
  }

 private:
  void marker(const Vec2& p, MarkerShape shape, float size, Color fill, Color stroke) {
    addMarker(scene_, p, shape, size, fill, stroke);
  }

  void legend() {
    std::vector<LegendEntry>& e = scene_.legend.entries;
    auto line = [](Color c, float w, LineStyle s) { return render::LegendLine{c, w, s}; };
    auto mark = [](MarkerShape s, float size, Color f, Color st) {
      return render::LegendMarker{s, size, f, st, pal::markerStrokeWidthPx};
    };
    addFieldLegend(field_, e);
    if (drewInitial_)
      e.push_back({"Initial track", std::nullopt,
                   line(pal::initialTrack, pal::flownWidthPx, LineStyle::Solid), std::nullopt});
    if (drewReplanned_)
      e.push_back({"Replanned track", std::nullopt,
                   line(pal::replannedTrack, pal::flownWidthPx, LineStyle::Solid), std::nullopt});
    if (drewTarget_)
      e.push_back(
          {"Target", std::nullopt, std::nullopt,
           mark(MarkerShape::Diamond, pal::targetSizePx, pal::targetFill, pal::targetStroke)});
    if (drewMove_)
      e.push_back({"Target move", std::nullopt,
                   line(pal::targetMove, pal::targetMoveWidthPx, LineStyle::Dotted),
                   mark(MarkerShape::Diamond, pal::targetSizePx, pal::fadedTargetFill,
                        pal::fadedTargetStroke)});
    if (drewHit_)
      e.push_back(
          {"Hit", std::nullopt, std::nullopt,
           mark(MarkerShape::Star, pal::hitMarkSizePx, pal::hitMarkFill, pal::hitMarkStroke)});
    if (drewStart_)
      e.push_back({"Start", std::nullopt, std::nullopt,
                   mark(MarkerShape::Square, pal::startSizePx, pal::startFill, pal::startFill)});
    if (drewUav_)
      e.push_back({"UAV", std::nullopt, std::nullopt,
                   mark(MarkerShape::Aircraft, 16.0f, pal::uavFill, pal::uavStroke)});
    if (drewDestroyed_)
      e.push_back(
          {"UAV destroyed", std::nullopt, std::nullopt,
           mark(MarkerShape::X, pal::destroyedSizePx, pal::uavStroke, pal::destroyedStroke)});
  }

  const sim::World& w_;
  const FigureOptions& o_;
  render::Scene scene_;
  DensityStyle style_;
  FieldDrawn field_;
  bool drewInitial_ = false, drewReplanned_ = false;
  bool drewTarget_ = false, drewMove_ = false, drewHit_ = false, drewStart_ = false,
       drewUav_ = false, drewDestroyed_ = false;
};

std::vector<int> allFoundReplans(const sim::World& w) {
  std::vector<int> ids;
  for (const sim::Replan& r : w.recording().replans)
    if (r.plan.found()) ids.push_back(r.id);
  return ids;
}

}  // namespace

std::vector<Leg> missionLegs(const sim::World& world) {
  std::vector<Leg> legs;
  for (const sim::Replan& r : world.recording().replans) {
    if (!r.plan.found()) continue;
    if (r.initialOfLeg || legs.empty() || legs.back().target != r.target) {
      legs.push_back({r.target, {}, r.time, world.time()});
    }
    legs.back().replans.push_back(r.id);
  }
  for (Leg& leg : legs) {
    const sim::TargetState& t = world.targets()[leg.target];
    if (t.hit) leg.endTime = t.hitTime;
  }
  return legs;
}

render::Scene missionScene(const sim::World& world, const FigureOptions& options) {
  SceneBuilder b(world, options);
  const std::vector<int> plans = allFoundReplans(world);
  b.heat();
  b.threats();
  b.roadmap();
  b.planned(plans);
  b.flown(plans, world.scenario().uav.start);
  std::vector<int> all(world.targets().size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  b.targets(all);
  b.startPoint(world.scenario().uav.start);
  b.uav();
  b.destruction();
  b.title("mission, t = " + sim::formatted("%.0f s", world.time()));
  b.hud();
  return b.take();
}

render::Scene legScene(const sim::World& world, size_t legIndex, const FigureOptions& options) {
  const std::vector<Leg> legs = missionLegs(world);
  const Leg& leg = legs.at(legIndex);
  const sim::Replan& first = world.recording().replans[leg.replans.front()];
  SceneBuilder b(world, options);
  b.heat();
  b.threats();
  b.roadmap();
  b.planned(leg.replans);
  b.flown(leg.replans, first.from);
  b.targets({leg.target});
  b.startPoint(first.from);
  b.title("leg " + std::to_string(legIndex + 1) + ", attack on " +
          world.scenario().targets[leg.target].id);
  // No HUD: a leg figure is a still of a finished leg, like the paper's; the HUD describes the
  // world now, which is after the leg.
  return b.take();
}

}  // namespace uav::figure

#include "geo/run_features.h"

#include <algorithm>
#include <map>

#include "geo/geodesic.h"
#include "geo/printed_degrees.h"
#include "geo/threat_lifetimes.h"

namespace uav::geo {

using nlohmann::json;
using nlohmann::ordered_json;
using planner::Vec2;

namespace {

constexpr FieldType S = FieldType::String, I = FieldType::Integer, R = FieldType::Real;

const std::map<std::string, std::vector<Field>>& schemas() {
  static const std::map<std::string, std::vector<Field>> all{
      {"flown_track",
       {{"kind", S},
        {"scenario", S},
        {"method", S},
        {"outcome", S},
        {"sim_time_s", R},
        {"length_km", R},
        {"geodesic_length_km", R},
        {"threat_cost", R}}},
      {"plan",
       {{"kind", S},
        {"plan_id", I},
        {"plan", S},
        {"reason", S},
        {"time_s", R},
        {"target", S},
        {"method", S},
        {"k", R},
        {"length_km", R},
        {"geodesic_length_km", R},
        {"fuel", R},
        {"threat", R},
        {"cost_J", R}}},
      {"radar",
       {{"kind", S},
        {"id", S},
        {"lifetime", I},
        {"kill_radius_km", R},
        {"gain_km4", R},
        {"appears_s", R},
        {"removed_s", R}}},
      {"kill_zone",
       {{"kind", S},
        {"id", S},
        {"lifetime", I},
        {"kill_radius_km", R},
        {"appears_s", R},
        {"removed_s", R}}},
      {"sam",
       {{"kind", S},
        {"id", S},
        {"lifetime", I},
        {"range_km", R},
        {"relative_height_km", R},
        {"gain", R},
        {"appears_s", R},
        {"removed_s", R}}},
      {"sam_range",
       {{"kind", S},
        {"id", S},
        {"lifetime", I},
        {"range_km", R},
        {"appears_s", R},
        {"removed_s", R}}},
      {"target", {{"kind", S}, {"id", S}}},
      {"target_move", {{"kind", S}, {"id", S}, {"time_s", R}}},
      {"hit", {{"kind", S}, {"target", S}, {"time_s", R}}},
  };
  return all;
}

bool isUavKind(const std::string& kind) {
  return kind == "flown_track" || kind == "plan" || kind == "hit";
}

/// A team's schemas: a UAV's kinds with `uav` after `kind` (and the flown track the UAV's
/// `status`), so that a GIS layer of a team's file can be filtered by UAV; the field's as a
/// lone UAV's.
const std::map<std::string, std::vector<Field>>& teamSchemas() {
  static const std::map<std::string, std::vector<Field>> all = [] {
    std::map<std::string, std::vector<Field>> out = schemas();
    for (auto& [kind, fields] : out) {
      if (!isUavKind(kind)) continue;
      std::vector<Field> tagged{fields.front(), {"uav", S}};
      if (kind == "flown_track") tagged.push_back({"status", S});
      tagged.insert(tagged.end(), fields.begin() + 1, fields.end());
      fields = tagged;
    }
    return out;
  }();
  return all;
}

/// The properties of kind in its schema's order: kind first, then each value from values
/// (null where values has none).
ordered_json propertiesOf(const std::string& kind, const json& values, Crew crew) {
  ordered_json p;
  for (const Field& f : fieldsOf(kind, crew))
    p[f.name] = std::string(f.name) == "kind" ? json(kind) : values.value(f.name, json(nullptr));
  return p;
}

Vec2 pointOf(const json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>()};
}

json orNull(const std::optional<double>& x) {
  return x ? json(*x) : json(nullptr);
}

double kilometres(double metres) {
  return metres / 1000.0;
}

/// Adds points between a and b (km, mapped to pa and pb) until every chord is within the
/// tolerance of the mapped segment; depth bounds the halvings (2^-30 of a segment).
void refine(const Vec2& a, const Vec2& b, const LatLon& pa, const LatLon& pb,
            const GeoReference& geo, int depth, std::vector<LatLon>& out) {
  const Vec2 m = 0.5 * (a + b);
  const LatLon pm = printed(geo.toLatLon(m));
  const LatLon straight{0.5 * (pa.latDeg + pb.latDeg), 0.5 * (pa.lonDeg + pb.lonDeg)};
  const double stray =
      std::max(geodesicDistanceM(pm, straight), distanceToGeodesicSegmentM(pm, pa, pb));
  if (depth >= 30 || stray <= kMappedChordToleranceM) return;
  refine(a, m, pa, pm, geo, depth + 1, out);
  out.push_back(pm);
  refine(m, b, pm, pb, geo, depth + 1, out);
}

}  // namespace

const std::vector<std::string>& featureKinds() {
  static const std::vector<std::string> kinds{"flown_track", "plan",        "radar",
                                              "kill_zone",   "sam",         "sam_range",
                                              "target",      "target_move", "hit"};
  return kinds;
}

const std::vector<Field>& fieldsOf(const std::string& kind, Crew crew) {
  static const std::vector<Field> none;
  const auto& all = crew == Crew::Team ? teamSchemas() : schemas();
  const auto it = all.find(kind);
  return it == all.end() ? none : it->second;
}

std::vector<LatLon> mapLine(const std::vector<Vec2>& line, const GeoReference& geo) {
  std::vector<LatLon> out;
  for (size_t i = 0; i < line.size(); ++i) {
    const LatLon p = printed(geo.toLatLon(line[i]));
    if (i > 0) refine(line[i - 1], line[i], out.back(), p, geo, 0, out);
    out.push_back(p);
  }
  return out;
}

std::vector<Vec2> flownTrack(const RunRecord& run) {
  std::vector<Vec2> line{run.scenario.uav.start};
  for (const TrackPoint& p : run.track) line.push_back(p.km);
  return line;
}

std::vector<Vec2> firstPlanPath(const RunRecord& run) {
  std::vector<Vec2> path;
  for (const json& p : run.plans.value("plans", json::array()))
    if (p.contains("path") && p["path"].size() >= 2) {
      for (const json& q : p["path"]) path.push_back(pointOf(q));
      break;
    }
  return path;
}

namespace {

/// Features made on the ground into one list; a team UAV's (`uav` set) carry its id, its
/// flown track its status too.
class FeatureSink {
 public:
  FeatureSink(const GeoReference& geo, std::vector<Feature>& out,
              const TeamUavRecord* uav = nullptr)
      : geo_(geo), out_(out), uav_(uav) {}

  Feature* line(const std::string& kind, const std::vector<Vec2>& km, json values) {
    Feature f;
    f.kind = kind;
    f.type = GeometryType::LineString;
    f.coordinates = mapLine(km, geo_);
    values["geodesic_length_km"] = kilometres(geodesicLengthM(f.coordinates));
    f.properties = properties(kind, std::move(values));
    out_.push_back(std::move(f));
    return &out_.back();
  }
  Feature* point(const std::string& kind, const Vec2& p, json values) {
    Feature f;
    f.kind = kind;
    f.coordinates = {printed(geo_.toLatLon(p))};
    f.properties = properties(kind, std::move(values));
    out_.push_back(std::move(f));
    return &out_.back();
  }
  void push(Feature f) { out_.push_back(std::move(f)); }
  const GeoReference& geo() const { return geo_; }
  bool tagged() const { return uav_ != nullptr; }

 private:
  ordered_json properties(const std::string& kind, json values) const {
    if (!uav_) return propertiesOf(kind, values, Crew::Lone);
    values["uav"] = uav_->id;
    values["status"] = uav_->status;  // only the flown track's schema has it
    return propertiesOf(kind, values, Crew::Team);
  }

  const GeoReference& geo_;
  std::vector<Feature>& out_;
  const TeamUavRecord* uav_;
};

/// The UAV's flown track from its start, and each plan with a path.
void addFlights(const RunRecord& run, FeatureSink& sink) {
  const json& s = run.summary;
  const json track = s.value("track", json::object());
  const std::vector<Vec2> flown = flownTrack(run);
  // A team's UAV that never flew a step has no line to draw (a LineString needs two points); a
  // lone UAV's track is drawn as it always was.
  if (flown.size() >= 2 || !sink.tagged())
    sink.line("flown_track", flown,
              {{"scenario", s.value("scenario", "")},
               {"method", s.value("method", "")},
               {"outcome", s.value("outcome", "")},
               {"sim_time_s", s.value("sim_time_s", 0.0)},
               {"length_km", track.value("length_km", 0.0)},
               {"threat_cost", track.value("threat_cost", 0.0)}});
  for (const json& p : run.plans.value("plans", json::array())) {
    if (!p.contains("path") || p["path"].size() < 2) continue;
    std::vector<Vec2> path;
    for (const json& q : p["path"]) path.push_back(pointOf(q));
    const json cost = p.value("cost", json::object());
    Feature* f = sink.line("plan", path,
                           {{"plan_id", p.value("id", 0)},
                            {"plan", p.value("kind", "")},
                            {"reason", p.value("reason", "")},
                            {"time_s", p.value("time_s", 0.0)},
                            {"target", p.value("target", "")},
                            {"method", p.value("method", "")},
                            {"k", p.value("k", 0.0)},
                            {"length_km", p.value("length_km", 0.0)},
                            {"fuel", cost.value("fuel", 0.0)},
                            {"threat", cost.value("threat", json(nullptr))},
                            {"cost_J", cost.value("total", json(nullptr))}});
    f->beginS = p.value("time_s", 0.0);
  }
}

/// What every UAV of the run shares: each threat lifetime's point followed by its circle, the
/// targets and their moves.
void addField(const sim::Scenario& scenario, const json& summary, FeatureSink& sink) {
  for (const ThreatLifetime& t : threatLifetimes(scenario)) {
    json values{{"id", t.id},
                {"lifetime", t.lifetime},
                {"appears_s", t.appearsS},
                {"removed_s", orNull(t.removedS)}};
    const char* kind = t.sam ? "sam" : "radar";
    const char* circleKind = t.sam ? "sam_range" : "kill_zone";
    const char* radiusName = t.sam ? "range_km" : "kill_radius_km";
    values[radiusName] = t.radiusKm;
    json pointValues = values;
    if (t.sam) {
      pointValues["relative_height_km"] = t.relativeHeightKm;
      pointValues["gain"] = t.gain;
    } else {
      pointValues["gain_km4"] = t.gain;
    }
    Feature* p = sink.point(kind, t.position, pointValues);
    p->id = t.featureId;
    p->beginS = t.appearsS;
    p->endS = t.removedS;
    if (!(t.radiusKm > 0)) continue;
    Feature circle;
    circle.kind = circleKind;
    circle.id = t.featureId + " " + circleKind;
    circle.type = GeometryType::Polygon;
    for (const LatLon& q : geodesicCircle(sink.geo().toLatLon(t.position), t.radiusKm * 1000.0))
      circle.coordinates.push_back(printed(q));
    circle.properties = propertiesOf(circleKind, values, Crew::Lone);
    circle.beginS = t.appearsS;
    circle.endS = t.removedS;
    sink.push(std::move(circle));
  }
  for (const sim::TargetSpec& t : scenario.targets)
    sink.point("target", t.position, {{"id", t.id}});
  for (const json& m : summary.value("target_moves", json::array())) {
    Feature* f = sink.point("target_move", pointOf(m["to_km"]),
                            {{"id", m.value("target", "")}, {"time_s", m.value("time_s", 0.0)}});
    f->atS = m.value("time_s", 0.0);
  }
}

/// The UAV at each of its hits.
void addHits(const RunRecord& run, FeatureSink& sink) {
  for (const json& t : run.summary.value("targets", json::array()))
    if (t.value("hit", false)) {
      Feature* f =
          sink.point("hit", pointOf(t["hit_position_km"]),
                     {{"target", t.value("id", "")}, {"time_s", t.value("hit_time_s", 0.0)}});
      f->atS = t.value("hit_time_s", 0.0);
    }
}

}  // namespace

std::vector<Feature> runFeatures(const RunRecord& run, const GeoReference& geo) {
  std::vector<Feature> out;
  FeatureSink sink(geo, out);
  addFlights(run, sink);
  addField(run.scenario, run.summary, sink);
  addHits(run, sink);
  return out;
}

TeamFeatures teamFeatures(const TeamRecord& team, const GeoReference& geo) {
  TeamFeatures out;
  for (const TeamUavRecord& uav : team.uavs) {
    TeamFeatures::Uav& u = out.uavs.emplace_back();
    u.id = uav.id;
    FeatureSink sink(geo, u.features, &uav);
    addFlights(uav.run, sink);
    addHits(uav.run, sink);
  }
  FeatureSink field(geo, out.field);
  addField(team.scenario, team.summary, field);
  return out;
}

}  // namespace uav::geo

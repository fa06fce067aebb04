#include "geo/export.h"

#include <cmath>
#include <cstdio>
#include <algorithm>
#include <functional>
#include <sstream>

namespace uav::geo {

using nlohmann::json;
using nlohmann::ordered_json;
using planner::Vec2;

namespace {

constexpr int kCircleVertices = 72;

double degrees7(double x) { return std::round(x * 1e7) / 1e7; }

ordered_json lonLat(const GeoReference& geo, const Vec2& km) {
  const LatLon p = geo.toLatLon(km);
  return ordered_json::array({degrees7(p.lonDeg), degrees7(p.latDeg)});
}

Vec2 pointOf(const json& j) { return {j.at(0).get<double>(), j.at(1).get<double>()}; }

/// The flown track from the start: track.csv's rows follow the steps.
std::vector<Vec2> flownTrack(const RunRecord& run) {
  std::vector<Vec2> line{run.scenario.uav.start};
  for (const TrackPoint& p : run.track) line.push_back(p.km);
  return line;
}

/// A kill circle in km (counterclockwise, closed), as the planner sees it: the plane's circle.
std::vector<Vec2> circle(const Vec2& centre, double radius) {
  std::vector<Vec2> ring;
  for (int i = 0; i <= kCircleVertices; ++i) {
    const double a = 2.0 * M_PI * (i % kCircleVertices) / kCircleVertices;
    ring.push_back(centre + radius * Vec2(std::cos(a), std::sin(a)));
  }
  return ring;
}

/// Every threat that the run knew, those of events with the time they appeared.
struct ThreatItem {
  bool sam = false;
  std::string id;
  Vec2 position{0, 0};
  double radius = 0;  ///< kill radius (radar) or range (SAM), km
  double height = 0;  ///< SAM relative height, km
  double appears = -1;
  double gain = 0;
};
std::vector<ThreatItem> threatsOf(const sim::Scenario& sc) {
  std::vector<ThreatItem> out;
  for (const planner::Radar& r : sc.threats.radars)
    out.push_back({false, r.id, r.position, r.killRadius, 0, -1, r.gain});
  for (const planner::SamSite& s : sc.threats.sams)
    out.push_back({true, s.id, s.position, s.range, s.relativeHeight, -1, s.gain});
  for (const sim::ThreatEvent& e : sc.events) {
    if (e.kind == sim::ThreatEvent::Kind::AddRadar)
      out.push_back({false, e.radar.id, e.radar.position, e.radar.killRadius, 0, e.atTime, e.radar.gain});
    if (e.kind == sim::ThreatEvent::Kind::AddSam)
      out.push_back({true, e.sam.id, e.sam.position, e.sam.range, e.sam.relativeHeight, e.atTime, e.sam.gain});
  }
  return out;
}

/// What every format draws, in one order: a visitor per kind of feature.
struct FeatureVisitor {
  std::function<void(const std::vector<Vec2>&, const ordered_json&)> line;
  std::function<void(const Vec2&, const ordered_json&)> point;
  std::function<void(const std::vector<Vec2>&, const ordered_json&)> polygon;
};

void visitRun(const RunRecord& run, const FeatureVisitor& v) {
  const json& s = run.summary;
  const json& track = s.value("track", json::object());
  v.line(flownTrack(run), ordered_json{{"kind", "flown_track"},
                                       {"scenario", s.value("scenario", "")},
                                       {"method", s.value("method", "")},
                                       {"outcome", s.value("outcome", "")},
                                       {"sim_time_s", s.value("sim_time_s", 0.0)},
                                       {"length_km", track.value("length_km", 0.0)},
                                       {"threat_cost", track.value("threat_cost", 0.0)}});
  for (const json& p : run.plans["plans"]) {
    if (!p.contains("path") || p["path"].size() < 2) continue;
    std::vector<Vec2> path;
    for (const json& q : p["path"]) path.push_back(pointOf(q));
    const json cost = p.value("cost", json::object());
    v.line(path, ordered_json{{"kind", "plan"},
                              {"plan_id", p.value("id", 0)},
                              {"plan", p.value("kind", "")},
                              {"reason", p.value("reason", "")},
                              {"time_s", p.value("time_s", 0.0)},
                              {"target", p.value("target", "")},
                              {"method", p.value("method", "")},
                              {"k", p.value("k", 0.0)},
                              {"length_km", p.value("length_km", 0.0)},
                              {"fuel", cost.value("fuel", 0.0)},
                              {"threat", cost.contains("threat") ? cost["threat"] : json(nullptr)},
                              {"cost_J", cost.contains("total") ? cost["total"] : json(nullptr)}});
  }
  for (const ThreatItem& t : threatsOf(run.scenario)) {
    ordered_json props{{"kind", t.sam ? "sam" : "radar"}, {"id", t.id}};
    if (t.sam) {
      props["range_km"] = t.radius;
      props["relative_height_km"] = t.height;
      props["gain"] = t.gain;
    } else {
      props["kill_radius_km"] = t.radius;
      props["gain_km4"] = t.gain;
    }
    if (t.appears >= 0) props["appears_s"] = t.appears;
    v.point(t.position, props);
    if (!t.sam && t.radius > 0) {
      ordered_json zone{{"kind", "kill_zone"}, {"id", t.id}, {"kill_radius_km", t.radius}};
      if (t.appears >= 0) zone["appears_s"] = t.appears;
      v.polygon(circle(t.position, t.radius), zone);
    }
  }
  for (const sim::TargetSpec& t : run.scenario.targets) {
    v.point(t.position, ordered_json{{"kind", "target"}, {"id", t.id}});
  }
  for (const json& m : s.value("target_moves", json::array()))
    v.point(pointOf(m["to_km"]), ordered_json{{"kind", "target_move"},
                                              {"id", m.value("target", "")},
                                              {"time_s", m.value("time_s", 0.0)}});
  for (const json& t : s.value("targets", json::array()))
    if (t.value("hit", false))
      v.point(pointOf(t["hit_position_km"]), ordered_json{{"kind", "hit"},
                                                          {"target", t.value("id", "")},
                                                          {"time_s", t.value("hit_time_s", 0.0)}});
}

double crossTrackKm(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string valueText(const ordered_json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

}  // namespace

std::string exportGeoJson(const RunRecord& run, const GeoReference& geo) {
  ordered_json features = ordered_json::array();
  auto feature = [&](const char* type, ordered_json coordinates, const ordered_json& props) {
    features.push_back({{"type", "Feature"},
                        {"geometry", {{"type", type}, {"coordinates", std::move(coordinates)}}},
                        {"properties", props}});
  };
  FeatureVisitor v;
  v.line = [&](const std::vector<Vec2>& line, const ordered_json& props) {
    ordered_json c = ordered_json::array();
    for (const Vec2& p : line) c.push_back(lonLat(geo, p));
    feature("LineString", c, props);
  };
  v.point = [&](const Vec2& p, const ordered_json& props) { feature("Point", lonLat(geo, p), props); };
  v.polygon = [&](const std::vector<Vec2>& ring, const ordered_json& props) {
    ordered_json c = ordered_json::array();
    for (const Vec2& p : ring) c.push_back(lonLat(geo, p));
    feature("Polygon", ordered_json::array({c}), props);
  };
  visitRun(run, v);
  ordered_json doc{{"type", "FeatureCollection"},
                   {"name", run.scenario.name},
                   {"features", features}};
  return doc.dump(1) + "\n";
}

std::string exportKml(const RunRecord& run, const GeoReference& geo) {
  std::ostringstream k;
  k.precision(10);
  auto coords = [&](const std::vector<Vec2>& line) {
    std::string out;
    char text[64];
    for (const Vec2& p : line) {
      const LatLon q = geo.toLatLon(p);
      std::snprintf(text, sizeof text, "%.7f,%.7f,0 ", q.lonDeg, q.latDeg);
      out += text;
    }
    return out;
  };
  auto data = [&](const ordered_json& props) {
    std::string out = "<ExtendedData>";
    for (const auto& [key, value] : props.items())
      out += "<Data name=\"" + xmlEscape(key) + "\"><value>" + xmlEscape(valueText(value)) + "</value></Data>";
    return out + "</ExtendedData>";
  };
  auto name = [&](const ordered_json& props) {
    const std::string kind = props.value("kind", "");
    if (props.contains("id")) return kind + " " + valueText(props["id"]);
    if (props.contains("plan_id")) return "plan " + valueText(props["plan_id"]) + " (" + valueText(props["reason"]) + ")";
    if (props.contains("target")) return kind + " " + valueText(props["target"]);
    return kind;
  };
  k << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n"
    << "<name>" << xmlEscape(run.scenario.name) << "</name>\n"
    // Colours are aabbggrr, as the figures': flown dark, initial green, replanned red.
    << "<Style id=\"flown\"><LineStyle><color>ff202020</color><width>3</width></LineStyle></Style>\n"
    << "<Style id=\"initial\"><LineStyle><color>ff00a000</color><width>2</width></LineStyle></Style>\n"
    << "<Style id=\"replanned\"><LineStyle><color>ff0000e0</color><width>2</width></LineStyle></Style>\n"
    << "<Style id=\"zone\"><LineStyle><color>ff3030d0</color></LineStyle><PolyStyle><color>403030ff</color></PolyStyle></Style>\n";
  FeatureVisitor v;
  v.line = [&](const std::vector<Vec2>& line, const ordered_json& props) {
    const std::string style = props["kind"] == "flown_track" ? "flown" : props.value("plan", "") == "initial" ? "initial" : "replanned";
    k << "<Placemark><name>" << xmlEscape(name(props)) << "</name><styleUrl>#" << style << "</styleUrl>"
      << data(props) << "<LineString><tessellate>1</tessellate><coordinates>" << coords(line)
      << "</coordinates></LineString></Placemark>\n";
  };
  v.point = [&](const Vec2& p, const ordered_json& props) {
    k << "<Placemark><name>" << xmlEscape(name(props)) << "</name>" << data(props)
      << "<Point><coordinates>" << coords({p}) << "</coordinates></Point></Placemark>\n";
  };
  v.polygon = [&](const std::vector<Vec2>& ring, const ordered_json& props) {
    k << "<Placemark><name>" << xmlEscape(name(props)) << "</name><styleUrl>#zone</styleUrl>" << data(props)
      << "<Polygon><outerBoundaryIs><LinearRing><coordinates>" << coords(ring)
      << "</coordinates></LinearRing></outerBoundaryIs></Polygon></Placemark>\n";
  };
  visitRun(run, v);
  k << "</Document>\n</kml>\n";
  return k.str();
}

std::vector<size_t> thin(const std::vector<Vec2>& line, double tol) {
  if (line.size() <= 2) {
    std::vector<size_t> all;
    for (size_t i = 0; i < line.size(); ++i) all.push_back(i);
    return all;
  }
  std::vector<bool> keep(line.size(), false);
  keep.front() = keep.back() = true;
  std::vector<std::pair<size_t, size_t>> stack{{0, line.size() - 1}};  // iterative: no deep recursion
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    double worst = -1;
    size_t at = a;
    for (size_t i = a + 1; i < b; ++i) {
      const double d = crossTrackKm(line[i], line[a], line[b]);
      if (d > worst) worst = d, at = i;
    }
    if (worst > tol) {
      keep[at] = true;
      stack.push_back({a, at});
      stack.push_back({at, b});
    }
  }
  std::vector<size_t> out;
  for (size_t i = 0; i < line.size(); ++i)
    if (keep[i]) out.push_back(i);
  return out;
}

std::string exportQgcPlan(const RunRecord& run, const GeoReference& geo, const QgcOptions& o,
                          size_t& waypoints) {
  std::vector<Vec2> line;
  if (o.plannedTrack) {
    for (const json& p : run.plans["plans"])
      if (p.contains("path") && p["path"].size() >= 2) {
        for (const json& q : p["path"]) line.push_back(pointOf(q));
        break;
      }
    if (line.empty()) throw sim::ScenarioError({run.dir + "/plans.json: no plan with a path to export"});
  } else {
    line = flownTrack(run);
  }
  const std::vector<size_t> kept = thin(line, o.toleranceM / 1000.0);
  const LatLon home = geo.toLatLon(line.front());
  ordered_json items = ordered_json::array();
  int seq = 1;
  for (size_t i : kept) {
    const LatLon p = geo.toLatLon(line[i]);
    items.push_back({{"AMSLAltAboveTerrain", nullptr},
                     {"Altitude", o.altitudeM},
                     {"AltitudeMode", 1},
                     {"autoContinue", true},
                     {"command", 16},  // MAV_CMD_NAV_WAYPOINT
                     {"doJumpId", seq++},
                     {"frame", 3},  // MAV_FRAME_GLOBAL_RELATIVE_ALT
                     {"params", {0, 0, 0, nullptr, p.latDeg, p.lonDeg, o.altitudeM}},
                     {"type", "SimpleItem"}});
  }
  waypoints = items.size();
  ordered_json plan{
      {"fileType", "Plan"},
      {"geoFence", {{"circles", ordered_json::array()}, {"polygons", ordered_json::array()}, {"version", 2}}},
      {"groundStation", "uavsim"},
      {"mission",
       {{"cruiseSpeed", run.scenario.uav.speed * 1000.0},
        {"firmwareType", 12},  // MAV_AUTOPILOT_PX4; QGroundControl asks on load for another
        {"globalPlanAltitudeMode", 1},
        {"hoverSpeed", 5},
        {"items", items},
        {"plannedHomePosition", {home.latDeg, home.lonDeg, 0}},
        {"vehicleType", 1},  // MAV_TYPE_FIXED_WING
        {"version", 2}}},
      {"rallyPoints", {{"points", ordered_json::array()}, {"version", 2}}},
      {"version", 1}};
  return plan.dump(4) + "\n";
}

}  // namespace uav::geo

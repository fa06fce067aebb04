#include "geo/export.h"

#include "geo/json_text.h"
#include "geo/run_features.h"

namespace uav::geo {

using nlohmann::ordered_json;

namespace {

ordered_json position(const LatLon& p) {
  return ordered_json::array({p.lonDeg, p.latDeg});
}

ordered_json geometryOf(const Feature& f) {
  ordered_json c = ordered_json::array();
  switch (f.type) {
    case GeometryType::Point:
      return {{"type", "Point"}, {"coordinates", position(f.coordinates.at(0))}};
    case GeometryType::LineString:
      for (const LatLon& p : f.coordinates) c.push_back(position(p));
      return {{"type", "LineString"}, {"coordinates", c}};
    case GeometryType::Polygon:
      for (const LatLon& p : f.coordinates) c.push_back(position(p));
      return {{"type", "Polygon"}, {"coordinates", ordered_json::array({c})}};
  }
  return nullptr;
}

std::string featureCollection(const std::string& name, const std::vector<Feature>& features) {
  // One feature a line: a diff or grep shows which feature changed.
  std::string out = "{\"type\": \"FeatureCollection\", \"name\": " + ordered_json(name).dump() +
                    ", \"features\": [\n";
  for (size_t i = 0; i < features.size(); ++i) {
    const Feature& f = features[i];
    ordered_json j{{"type", "Feature"}};
    if (!f.id.empty()) j["id"] = f.id;
    j["properties"] = f.properties;
    j["geometry"] = geometryOf(f);
    out += jsonText(j) + (i + 1 < features.size() ? ",\n" : "\n");
  }
  return out + "]}\n";
}

}  // namespace

std::string exportGeoJson(const RunRecord& run, const GeoReference& geo) {
  return featureCollection(run.scenario.name, runFeatures(run, geo));
}

std::string exportGeoJson(const TeamRecord& team, const GeoReference& geo) {
  // One collection, the UAVs' features first: GIS tools take one layer per file, and `uav`
  // tells the UAVs apart within it.
  TeamFeatures parts = teamFeatures(team, geo);
  std::vector<Feature> features;
  for (TeamFeatures::Uav& u : parts.uavs)
    for (Feature& f : u.features) features.push_back(std::move(f));
  for (Feature& f : parts.field) features.push_back(std::move(f));
  return featureCollection(team.scenario.name, features);
}

std::string exportQgcPlan(const RunRecord& run, const GeoReference& geo, const QgcOptions& o,
                          size_t& waypoints) {
  const std::vector<planner::Vec2> km = o.plannedTrack ? firstPlanPath(run) : flownTrack(run);
  if (km.empty()) throw io::InputError({run.dir + "/plans.json: no plan with a path to export"});
  // Thinned on the ground, in the degrees printed: the legs an autopilot flies are geodesics
  // between these very waypoints.
  const std::vector<LatLon> line = mapLine(km, geo);
  const std::vector<size_t> kept = thinGeodesic(line, o.toleranceM);
  const LatLon home = line.front();
  ordered_json items = ordered_json::array();
  int seq = 1;
  for (size_t i : kept) {
    const LatLon p = line[i];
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
      {"geoFence",
       {{"circles", ordered_json::array()}, {"polygons", ordered_json::array()}, {"version", 2}}},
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
  return jsonText(plan, 4) + "\n";
}

}  // namespace uav::geo

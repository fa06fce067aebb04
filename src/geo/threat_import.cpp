#include "geo/threat_import.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "geo/geo_reference.h"
#include "io/read_file.h"
#include "sim/json_reader.h"

namespace uav::geo {

using nlohmann::ordered_json;
using sim::json::ObjectReader;
using sim::json::Presence;
using sim::json::Range;

namespace {

double millimetres(double km) { return std::round(km * 1e6) / 1e6; }

}  // namespace

ordered_json importThreats(const std::string& path, const sim::GeoSpec& origin) {
  const std::optional<std::string> text = io::readWholeFile(path);
  if (!text) throw sim::ScenarioError({path + ": cannot read the file"});
  sim::json::Problems problems(path);
  const auto doc = sim::json::parseJson(*text, problems);
  if (!doc) throw sim::ScenarioError(problems.list());
  const GeoReference geo(origin);
  ordered_json radars = ordered_json::array(), sams = ordered_json::array();
  std::set<std::string> ids;

  ObjectReader root(*doc, "", problems);
  if (root.valid()) {
    if (auto type = root.string("type", Presence::Required); type && *type != "FeatureCollection")
      problems.add("type", "expected \"FeatureCollection\", got \"" + *type + "\"");
    root.has("name");
    root.has("crs");
    const nlohmann::json* features = root.array("features", Presence::Required, "an array of features");
    for (size_t i = 0; features && i < features->size(); ++i) {
      const std::string at = sim::json::indexPath("features", i);
      ObjectReader f((*features)[i], at, problems);
      if (!f.valid()) continue;
      f.has("type");
      f.has("id");
      const size_t before = problems.size();
      std::optional<std::array<double, 2>> lonLat;
      if (auto g = f.object("geometry", Presence::Required)) {
        const auto type = g->string("type", Presence::Required);
        if (type && *type != "Point") {
          problems.add(g->pathOf("type"), "expected \"Point\" (a threat is a point), got \"" + *type + "\"");
          g->has("coordinates");  // not a point's: not judged as one
        } else if (auto c = g->point("coordinates", Presence::Required, "degrees")) {
          if (std::abs((*c)[0]) > 180 || std::abs((*c)[1]) > 90)
            problems.add(g->pathOf("coordinates"), "expected [longitude, latitude] in degrees (RFC 7946 order)");
          else
            lonLat = c;
        }
        g->finish();
      }
      auto p = f.object("properties", Presence::Required);
      if (!p) continue;
      const auto kind = p->choice("kind", Presence::Required, {"radar", "sam"});
      std::string id = (kind && *kind == "sam" ? "S" : "R") + std::to_string(i + 1);
      if (auto v = p->string("id", Presence::Optional, true)) id = *v;
      ordered_json threat{{"id", id}};
      if (kind == std::optional<std::string>("radar")) {
        if (auto r = p->number("kill_radius_km", Presence::Required, Range::atLeast(0))) threat["kill_radius_km"] = *r;
        if (auto g = p->number("gain_km4", Presence::Optional, Range::atLeast(0))) threat["gain_km4"] = *g;
      } else if (kind) {
        if (auto h = p->number("relative_height_km", Presence::Required, Range::atLeast(0))) threat["relative_height_km"] = *h;
        if (auto r = p->number("range_km", Presence::Optional, Range::atLeast(0))) threat["range_km"] = *r;
        if (auto g = p->number("gain", Presence::Optional, Range::atLeast(0))) threat["gain"] = *g;
      }
      // Other properties (a GIS layer's own columns, the export's "appears_s") are kept out.
      for (const char* other : {"appears_s", "name", "description"}) p->has(other);
      p->finish();
      f.finish();
      if (!ids.insert(id).second) problems.add(p->pathOf("id"), "\"" + id + "\" is used by an earlier feature");
      if (problems.size() != before || !lonLat || !kind) continue;
      const planner::Vec2 km = geo.toKm({(*lonLat)[1], (*lonLat)[0]});
      ordered_json position = ordered_json::array({millimetres(km.x()), millimetres(km.y())});
      ordered_json ordered{{"id", id}, {"position_km", position}};
      for (const auto& [k, v] : threat.items())
        if (k != "id") ordered[k] = v;
      (*kind == "radar" ? radars : sams).push_back(ordered);
    }
    root.finish();
  }
  if (!problems.empty()) throw sim::ScenarioError(problems.list());
  return ordered_json{{"radars", radars}, {"sams", sams}};
}

}  // namespace uav::geo

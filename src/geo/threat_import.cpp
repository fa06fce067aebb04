#include "geo/threat_import.h"

#include <cmath>
#include <optional>
#include <set>
#include <vector>

#include "geo/geo_reference.h"
#include "geo/geojson_checks.h"
#include "geo/run_features.h"
#include "io/json/json_reader.h"
#include "io/read_file.h"

namespace uav::geo {

using io::json::Json;
using io::json::ObjectReader;
using io::json::Presence;
using io::json::Range;
using nlohmann::ordered_json;

namespace {

/// km to 0.1 mm: the printed degrees (8 decimals, within 0.79 mm) and this stay within a
/// millimetre together.
double tenthsOfMillimetres(double km) {
  return std::round(km * 1e7) / 1e7;
}

/// One threat read from a feature, before the features without an id get theirs.
struct Candidate {
  size_t index = 0;
  bool sam = false;
  std::optional<std::string> id;  ///< given: the id property, or the feature's own "id"
  std::string idPath;             ///< where the given id came from, for messages
  LatLon position;
  ordered_json fields;  ///< the threat's properties but its id, in scenario order
};

bool isExportKind(const std::string& kind) {
  if (kind == "radar" || kind == "sam") return false;
  for (const std::string& k : featureKinds())
    if (k == kind) return true;
  return false;
}

/// The threat of one feature, or nothing (the problems reported, or skipped as an export's
/// feature that is no threat).
std::optional<Candidate> readFeature(const Json& feature, size_t index,
                                     io::json::Problems& problems,
                                     std::map<std::string, size_t>& skipped) {
  const std::string at = io::json::indexPath("features", index);
  ObjectReader f(feature, at, problems);
  if (!f.valid()) return std::nullopt;
  if (auto type = f.string("type", Presence::Required); type && *type != "Feature")
    problems.add(f.pathOf("type"), "expected \"Feature\", got \"" + *type + "\"");
  if (const Json* box = f.get("bbox", Presence::Optional, ""))
    checkBbox(*box, f.pathOf("bbox"), problems);
  const Json* featureId = f.get("id", Presence::Optional, "");
  // RFC 7946 allows "properties": null: a feature with no properties.
  const Json* rawProperties = f.get("properties", Presence::Required, "an object");
  if (rawProperties && !rawProperties->is_object() && !rawProperties->is_null()) {
    problems.add(f.pathOf("properties"),
                 "expected an object, got " + io::json::describeValue(*rawProperties));
    f.has("geometry");
    f.finish();
    return std::nullopt;
  }
  const Json properties =
      rawProperties && rawProperties->is_object() ? withoutNulls(*rawProperties) : Json::object();
  const Json kindValue = properties.value("kind", Json());
  if (kindValue.is_string() && isExportKind(kindValue.get<std::string>())) {
    ++skipped[kindValue.get<std::string>()];
    f.has("geometry");  // a track's or a zone's: not judged as a threat's
    f.finish();
    return std::nullopt;
  }
  const size_t before = problems.size();
  std::optional<LatLon> position;
  if (const Json* g = f.get("geometry", Presence::Required, "a Point")) {
    if (g->is_null()) {
      problems.add(f.pathOf("geometry"), "null, expected a Point (a threat is a point)");
    } else if (ObjectReader geometry(*g, f.pathOf("geometry"), problems); geometry.valid()) {
      const auto type = geometry.string("type", Presence::Required);
      if (type && *type != "Point") {
        problems.add(geometry.pathOf("type"),
                     "expected \"Point\" (a threat is a point), got \"" + *type + "\"");
        geometry.has("coordinates");  // not a point's: not judged as one
      } else if (const Json* c =
                     geometry.get("coordinates", Presence::Required, "[longitude, latitude]")) {
        position = readPosition(*c, geometry.pathOf("coordinates"), problems);
      }
      if (const Json* box = geometry.get("bbox", Presence::Optional, ""))
        checkBbox(*box, geometry.pathOf("bbox"), problems);
      geometry.finish();
    }
  }
  Candidate c;
  c.index = index;
  ObjectReader p(properties, f.pathOf("properties"), problems);
  const auto kind = p.choice("kind", Presence::Required, {"radar", "sam"});
  c.sam = kind && *kind == "sam";
  if (auto id = p.string("id", Presence::Optional, true)) {
    c.id = *id;
    c.idPath = p.pathOf("id");
  } else if (!p.has("id") && featureId && featureId->is_string() &&
             !featureId->get<std::string>().empty()) {
    // GDAL moves an "id" property to the feature's id; a number there is a record number.
    c.id = featureId->get<std::string>();
    c.idPath = f.pathOf("id");
  }
  // The export's second lifetime of R7 is "R7#2": a scenario's threats have one lifetime each.
  if (auto lifetime = p.integer("lifetime", Presence::Optional, 1);
      lifetime && *lifetime > 1 && c.id) {
    const std::string suffix = "#" + std::to_string(*lifetime);
    if (!c.id->ends_with(suffix)) *c.id += suffix;
  }
  if (kind && !c.sam) {
    if (auto r = p.number("kill_radius_km", Presence::Required, Range::atLeast(0)))
      c.fields["kill_radius_km"] = *r;
    if (auto g = p.number("gain_km4", Presence::Optional, Range::atLeast(0)))
      c.fields["gain_km4"] = *g;
  } else if (kind) {
    if (auto h = p.number("relative_height_km", Presence::Required, Range::atLeast(0)))
      c.fields["relative_height_km"] = *h;
    if (auto r = p.number("range_km", Presence::Optional, Range::atLeast(0)))
      c.fields["range_km"] = *r;
    if (auto g = p.number("gain", Presence::Optional, Range::atLeast(0))) c.fields["gain"] = *g;
  }
  // The export's times: a scenario's threats are there from the start (docs/export.md).
  (void)p.number("appears_s", Presence::Optional, Range::atLeast(0));
  (void)p.number("removed_s", Presence::Optional, Range::atLeast(0));
  for (const char* column : {"name", "description"}) p.has(column);  // a GIS layer's own
  p.finish();
  f.finish();
  if (problems.size() != before || !position || !kind) return std::nullopt;
  c.position = *position;
  return c;
}

}  // namespace

ThreatLayer importThreatLayer(const std::string& path, const sim::GeoSpec& origin) {
  const std::string text = io::readWholeFile(path);
  io::json::Problems problems(path);
  const auto doc = io::json::parseJson(text, problems);
  if (!doc) throw io::InputError(problems.list());
  ThreatLayer layer;
  std::vector<Candidate> threats;
  ObjectReader root(*doc, "", problems);
  if (root.valid()) {
    if (auto type = root.string("type", Presence::Required); type && *type != "FeatureCollection")
      problems.add("type", "expected \"FeatureCollection\", got \"" + *type + "\"");
    root.has("name");
    if (const Json* crs = root.get("crs", Presence::Optional, "")) checkCrs(*crs, "crs", problems);
    if (const Json* box = root.get("bbox", Presence::Optional, ""))
      checkBbox(*box, "bbox", problems);
    // What GDAL 3.9 and later write about the coordinates' precision.
    for (const char* gdal : {"xy_coordinate_resolution", "z_coordinate_resolution"}) root.has(gdal);
    const Json* features = root.array("features", Presence::Required, "an array of features");
    for (size_t i = 0; features && i < features->size(); ++i)
      if (auto c = readFeature((*features)[i], i, problems, layer.skipped))
        threats.push_back(std::move(*c));
    root.finish();
  }

  // The ids given come first: a feature without one takes R<n> or S<n>, n its number (from 1),
  // or the next number free when another feature is called so.
  std::map<std::string, size_t> owner;  // id -> index of the feature it is given by
  for (const Candidate& c : threats) {
    if (!c.id) continue;
    if (auto [it, fresh] = owner.emplace(*c.id, c.index); !fresh)
      problems.add(c.idPath, "\"" + *c.id + "\" is also the id of features[" +
                                 std::to_string(it->second) + "]");
  }
  for (Candidate& c : threats) {
    if (c.id) continue;
    for (size_t n = c.index + 1;; ++n) {
      const std::string id = (c.sam ? "S" : "R") + std::to_string(n);
      if (owner.emplace(id, c.index).second) {
        c.id = id;
        break;
      }
    }
  }
  if (!problems.empty()) throw io::InputError(problems.list());

  const GeoReference geo(origin);
  ordered_json radars = ordered_json::array(), sams = ordered_json::array();
  for (const Candidate& c : threats) {
    const planner::Vec2 km = geo.toKm(c.position);
    ordered_json threat{
        {"id", *c.id}, {"position_km", {tenthsOfMillimetres(km.x()), tenthsOfMillimetres(km.y())}}};
    for (const auto& [k, v] : c.fields.items()) threat[k] = v;
    (c.sam ? sams : radars).push_back(std::move(threat));
  }
  layer.threats = ordered_json{{"radars", radars}, {"sams", sams}};
  return layer;
}

std::string skippedSummary(const ThreatLayer& layer, const std::string& path) {
  size_t total = 0;
  std::string kinds;
  for (const std::string& kind : featureKinds())
    if (auto it = layer.skipped.find(kind); it != layer.skipped.end()) {
      total += it->second;
      kinds += (kinds.empty() ? "" : ", ") + std::to_string(it->second) + " " + kind;
    }
  if (total == 0) return "";
  return path + ": took " + std::to_string(layer.threats["radars"].size()) + " radars and " +
         std::to_string(layer.threats["sams"].size()) + " SAM sites; skipped " +
         std::to_string(total) + (total == 1 ? " feature" : " features") + " of an export that " +
         (total == 1 ? "is" : "are") + " not threats (" + kinds + ")";
}

ordered_json importThreats(const std::string& path, const sim::GeoSpec& origin) {
  return importThreatLayer(path, origin).threats;
}

}  // namespace uav::geo

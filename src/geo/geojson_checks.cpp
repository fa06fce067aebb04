#include "geo/geojson_checks.h"

#include <cctype>
#include <cmath>

namespace uav::geo {

using io::json::formatNumber;
using io::json::indexPath;
using io::json::Json;
using io::json::Problems;

namespace {

bool isLongitude(double x) {
  return x >= -180.0 && x <= 180.0;
}
bool isLatitude(double x) {
  return x >= -90.0 && x <= 90.0;
}

}  // namespace

std::optional<LatLon> readPosition(const Json& value, const std::string& path, Problems& problems) {
  if (!value.is_array() || value.size() < 2 || value.size() > 3) {
    problems.add(path,
                 "expected [longitude, latitude] or [longitude, latitude, height] in degrees "
                 "(RFC 7946), got " +
                     io::json::describeValue(value));
    return std::nullopt;
  }
  const auto lon = io::json::readNumber(value[0], indexPath(path, 0), problems);
  const auto lat = io::json::readNumber(value[1], indexPath(path, 1), problems);
  if (value.size() == 3) (void)io::json::readNumber(value[2], indexPath(path, 2), problems);
  if (!lon || !lat) return std::nullopt;
  bool ok = true;
  // [latitude, longitude], the order people say them in, is the usual mistake.
  const std::string swapped = isLatitude(*lon) && isLongitude(*lat)
                                  ? " (is the position [latitude, longitude]? RFC 7946's order "
                                    "is [longitude, latitude])"
                                  : "";
  if (!isLongitude(*lon)) {
    problems.add(indexPath(path, 0),
                 "longitude " + formatNumber(*lon) + " is out of range [-180, 180]");
    ok = false;
  }
  if (!isLatitude(*lat)) {
    problems.add(indexPath(path, 1),
                 "latitude " + formatNumber(*lat) + " is out of range [-90, 90]" + swapped);
    ok = false;
  }
  if (!ok) return std::nullopt;
  return LatLon{*lat, *lon};
}

void checkBbox(const Json& value, const std::string& path, Problems& problems) {
  if (!value.is_array() || (value.size() != 4 && value.size() != 6)) {
    problems.add(path,
                 "expected [west, south, east, north] (or with heights, [west, south, min "
                 "height, east, north, max height]) in degrees, got " +
                     io::json::describeValue(value));
    return;
  }
  const bool heights = value.size() == 6;
  const size_t east = heights ? 3 : 2, north = heights ? 4 : 3;
  std::optional<double> v[6];
  bool numbers = true;
  for (size_t i = 0; i < value.size(); ++i)
    if (!(v[i] = io::json::readNumber(value[i], indexPath(path, i), problems))) numbers = false;
  if (!numbers) return;
  const struct {
    size_t at;
    const char* name;
    bool latitude;
  } sides[] = {
      {0, "west", false}, {1, "south", true}, {east, "east", false}, {north, "north", true}};
  bool inRange = true;
  for (const auto& s : sides) {
    const double x = *v[s.at];
    if (s.latitude ? isLatitude(x) : isLongitude(x)) continue;
    problems.add(indexPath(path, s.at), std::string(s.name) + " " + formatNumber(x) +
                                            " is out of range " +
                                            (s.latitude ? "[-90, 90]" : "[-180, 180]"));
    inRange = false;
  }
  if (inRange && *v[1] > *v[north])
    problems.add(path,
                 "south " + formatNumber(*v[1]) + " is north of north " + formatNumber(*v[north]));
  if (heights && *v[2] > *v[5])
    problems.add(
        path, "min height " + formatNumber(*v[2]) + " is above max height " + formatNumber(*v[5]));
}

void checkCrs(const Json& value, const std::string& path, Problems& problems) {
  if (value.is_null()) return;
  const std::string expected =
      "expected WGS84 longitude and latitude "
      "(urn:ogc:def:crs:OGC:1.3:CRS84 or EPSG:4326); reproject the "
      "layer first (ogr2ogr -t_srs EPSG:4326 out.geojson in.geojson)";
  const Json* name = nullptr;
  if (value.is_object() && value.value("type", Json()) == "name" && value.contains("properties") &&
      value["properties"].is_object() && value["properties"].contains("name"))
    name = &value["properties"]["name"];
  if (name == nullptr || !name->is_string()) {
    problems.add(path, "not a named CRS, " + expected);
    return;
  }
  const std::string text = name->get<std::string>();
  std::string upper;
  for (char c : text) upper += char(std::toupper(static_cast<unsigned char>(c)));
  // "urn:ogc:def:crs:OGC:1.3:CRS84", "OGC:CRS84", "EPSG:4326", "urn:ogc:def:crs:EPSG::4326".
  const bool crs84 = upper.ends_with("CRS84");
  const bool epsg4326 = upper.find("EPSG") != std::string::npos && upper.ends_with(":4326");
  if (!crs84 && !epsg4326) problems.add(path, "\"" + text + "\" is another CRS, " + expected);
}

Json withoutNulls(const Json& object) {
  Json out = Json::object();
  for (const auto& [key, value] : object.items())
    if (!value.is_null()) out[key] = value;
  return out;
}

}  // namespace uav::geo

// KML 2.2 for Google Earth and GDAL (its LIBKML driver reads the typed fields): the features of
// run_features.h as Placemarks, each kind's properties declared once as a Schema.
#include <sstream>

#include "geo/export.h"
#include "geo/kml_time.h"
#include "geo/printed_degrees.h"
#include "geo/run_features.h"

namespace uav::geo {

using nlohmann::ordered_json;

namespace {

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

const char* kmlType(FieldType t) {
  switch (t) {
    case FieldType::String:
      return "string";
    case FieldType::Integer:
      return "int";
    case FieldType::Real:
      return "double";
  }
  return "string";
}

std::string valueText(const ordered_json& v) {
  return v.is_string() ? v.get<std::string>() : v.dump();
}

std::string coordinates(const std::vector<LatLon>& line) {
  std::string out;
  for (const LatLon& p : line) {
    if (!out.empty()) out += ' ';
    out += degreesText(p.lonDeg) + "," + degreesText(p.latDeg);
  }
  return out;
}

std::string nameOf(const Feature& f) {
  const ordered_json& p = f.properties;
  if (!f.id.empty()) {
    // A circle's id is its threat's, "R7#2 kill_zone": named "kill_zone R7#2".
    const std::string suffix = " " + f.kind;
    const bool circle = f.id.size() > suffix.size() && f.id.ends_with(suffix);
    return f.kind + " " + (circle ? f.id.substr(0, f.id.size() - suffix.size()) : f.id);
  }
  if (f.kind == "plan")
    return "plan " + valueText(p["plan_id"]) + " (" + valueText(p["reason"]) + ")";
  if (p.contains("id")) return f.kind + " " + valueText(p["id"]);
  if (p.contains("target")) return f.kind + " " + valueText(p["target"]);
  return f.kind;
}

std::string styleOf(const Feature& f) {
  if (f.kind == "flown_track") return "flown";
  if (f.kind == "plan")
    return f.properties.value("plan", "") == "initial" ? "initial" : "replanned";
  if (f.kind == "kill_zone") return "zone";
  if (f.kind == "sam_range") return "range";
  return "";
}

/// KML's TimePrimitive: a span for what exists a while (threats, plans), a stamp for a moment.
std::string timeOf(const Feature& f) {
  if (f.atS) return "<TimeStamp><when>" + kmlTime(*f.atS) + "</when></TimeStamp>";
  if (!f.beginS && !f.endS) return "";
  std::string span = "<TimeSpan>";
  if (f.beginS) span += "<begin>" + kmlTime(*f.beginS) + "</begin>";
  if (f.endS) span += "<end>" + kmlTime(*f.endS) + "</end>";
  return span + "</TimeSpan>";
}

std::string dataOf(const Feature& f) {
  std::string out = "<ExtendedData><SchemaData schemaUrl=\"#" + f.kind + "\">";
  for (const auto& [key, value] : f.properties.items())
    if (!value.is_null())
      out += "<SimpleData name=\"" + key + "\">" + xmlEscape(valueText(value)) + "</SimpleData>";
  return out + "</SchemaData></ExtendedData>";
}

std::string geometryOf(const Feature& f) {
  switch (f.type) {
    case GeometryType::Point:
      return "<Point><coordinates>" + coordinates(f.coordinates) + "</coordinates></Point>";
    case GeometryType::LineString:
      return "<LineString><tessellate>1</tessellate><coordinates>" + coordinates(f.coordinates) +
             "</coordinates></LineString>";
    case GeometryType::Polygon:
      return "<Polygon><tessellate>1</tessellate><outerBoundaryIs><LinearRing><coordinates>" +
             coordinates(f.coordinates) + "</coordinates></LinearRing></outerBoundaryIs></Polygon>";
  }
  return "";
}

/// The Document's start: its name, the styles, and a Schema per kind (KML wants them before the
/// features that use them).
void writeHead(std::ostringstream& k, const std::string& name, Crew crew) {
  k << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<kml "
       "xmlns=\"http://www.opengis.net/kml/2.2\">\n"
    << "<Document>\n<name>" << xmlEscape(name)
    << "</name>\n"
    // Colours are aabbggrr, as the figures': flown dark, initial green, replanned red.
    << "<Style "
       "id=\"flown\"><LineStyle><color>ff202020</color><width>3</width></LineStyle></Style>\n"
    << "<Style "
       "id=\"initial\"><LineStyle><color>ff00a000</color><width>2</width></LineStyle></Style>\n"
    << "<Style "
       "id=\"replanned\"><LineStyle><color>ff0000e0</color><width>2</width></LineStyle></Style>\n"
    << "<Style "
       "id=\"zone\"><LineStyle><color>ff3030d0</color></LineStyle><PolyStyle><color>403030ff</"
       "color></PolyStyle></Style>\n"
    << "<Style "
       "id=\"range\"><LineStyle><color>ff9c3b7a</color></LineStyle><PolyStyle><color>209c3b7a</"
       "color></PolyStyle></Style>\n";
  for (const std::string& kind : featureKinds()) {
    k << "<Schema name=\"" << kind << "\" id=\"" << kind << "\">";
    for (const Field& f : fieldsOf(kind, crew))
      k << "<SimpleField name=\"" << f.name << "\" type=\"" << kmlType(f.type) << "\"/>";
    k << "</Schema>\n";
  }
}

void writePlacemark(std::ostringstream& k, const Feature& f) {
  const std::string style = styleOf(f);
  // The order KML 2.2 requires: name, time, style, data, geometry.
  k << "<Placemark><name>" << xmlEscape(nameOf(f)) << "</name>" << timeOf(f)
    << (style.empty() ? "" : "<styleUrl>#" + style + "</styleUrl>") << dataOf(f) << geometryOf(f)
    << "</Placemark>\n";
}

void writeTail(std::ostringstream& k) {
  k << "</Document>\n</kml>\n";
}

}  // namespace

std::string exportKml(const RunRecord& run, const GeoReference& geo) {
  std::ostringstream k;
  writeHead(k, run.scenario.name, Crew::Lone);
  for (const Feature& f : runFeatures(run, geo)) writePlacemark(k, f);
  writeTail(k);
  return k.str();
}

std::string exportKml(const TeamRecord& team, const GeoReference& geo) {
  std::ostringstream k;
  writeHead(k, team.scenario.name, Crew::Team);
  const TeamFeatures parts = teamFeatures(team, geo);
  // A Folder per UAV: Google Earth shows and hides a UAV's lines together, GDAL's LIBKML reads
  // each as a layer of its own.
  for (const TeamFeatures::Uav& u : parts.uavs) {
    k << "<Folder><name>" << xmlEscape(u.id) << "</name>\n";
    for (const Feature& f : u.features) writePlacemark(k, f);
    k << "</Folder>\n";
  }
  for (const Feature& f : parts.field) writePlacemark(k, f);
  writeTail(k);
  return k.str();
}

}  // namespace uav::geo

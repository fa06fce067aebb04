#pragma once
/// `uavsim import-threats`: a GIS layer of points (GeoJSON) into a scenario's "threats" object
/// (docs/export.md): each Point feature's `kind` ("radar" or "sam") and its properties, its
/// position mapped to km about an origin. Takes what GIS tools write (bounding boxes, 3-D
/// points, null properties) and uavsim's own export (its other features skipped).
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "scenario/scenario.h"

namespace uav::geo {

/// {"radars": [...], "sams": [...]} as a scenario file holds them, positions in km to 0.1 mm.
/// Throws io::InputError naming each bad feature by index and property
/// ("FILE: features[3].properties.kill_radius_km: ..."): exit 2.
nlohmann::ordered_json importThreats(const std::string& path, const sim::GeoSpec& origin);

/// What importThreatLayer read: the threats, and the features of an export that are not
/// threats (tracks, plans, kill zones, targets, ...), counted by kind.
struct ThreatLayer {
  nlohmann::ordered_json threats;         ///< as importThreats returns it
  std::map<std::string, size_t> skipped;  ///< kind -> features of it left out
};

/// importThreats, with the count of the features it skipped.
ThreatLayer importThreatLayer(const std::string& path, const sim::GeoSpec& origin);

/// "FILE: took 14 radars and 6 SAM sites; skipped 42 features of an export that are not threats
/// (1 flown_track, 6 plan, ...)", or empty when none was skipped.
std::string skippedSummary(const ThreatLayer& layer, const std::string& path);

}  // namespace uav::geo

#pragma once
/// `uavsim import-threats`: a GIS layer of points (GeoJSON) into a scenario's "threats" object
/// (docs/export.md): each Point feature's `kind` ("radar" or "sam") and its properties, its
/// position mapped to km about an origin.
#include <nlohmann/json.hpp>
#include <string>

#include "sim/scenario.h"

namespace uav::geo {

/// {"radars": [...], "sams": [...]} as a scenario file holds them, positions in km to the
/// millimetre. Throws sim::ScenarioError naming each bad feature by index and property
/// ("FILE: features[3].properties.kill_radius_km: ..."): exit 2.
nlohmann::ordered_json importThreats(const std::string& path, const sim::GeoSpec& origin);

}  // namespace uav::geo

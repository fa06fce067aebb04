#pragma once
/// Reading the parts of a GeoJSON file (RFC 7946) that every layer has, as GIS tools write
/// them: positions (2-D or 3-D), bounding boxes and the old "crs" member. Each reports what is
/// wrong at its path and returns nothing on a problem.
#include <optional>
#include <string>

#include "geo/geo_reference.h"
#include "io/json/json_reader.h"

namespace uav::geo {

/// A position [longitude, latitude] or [longitude, latitude, height] in degrees; the height (a
/// KML's altitude, in metres) is dropped. A longitude out of [-180, 180] or a latitude out of
/// [-90, 90] is named as such, with a hint when the two look swapped.
std::optional<LatLon> readPosition(const io::json::Json& value, const std::string& path,
                                   io::json::Problems& problems);

/// A "bbox" member: [west, south, east, north] or [west, south, min height, east, north, max
/// height], finite, longitudes in [-180, 180], latitudes in [-90, 90], south <= north (west >
/// east is a box across the antimeridian). Reports a bbox that is not well-formed.
void checkBbox(const io::json::Json& value, const std::string& path, io::json::Problems& problems);

/// The "crs" member of GeoJSON before RFC 7946: null, or a named CRS that is WGS84 longitude
/// and latitude (OGC CRS84, EPSG:4326). Another CRS (a layer in UTM metres, say) is reported,
/// with how to reproject it.
void checkCrs(const io::json::Json& value, const std::string& path, io::json::Problems& problems);

/// object without its null members: a GIS round trip (GeoPackage, QGIS) writes null for every
/// column a feature has no value in, which means the same as leaving the property out.
io::json::Json withoutNulls(const io::json::Json& object);

}  // namespace uav::geo

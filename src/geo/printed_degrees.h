#pragma once
/// Degrees as every export prints them (GeoJSON, KML, QGroundControl): 8 decimals, the fewest
/// that keep a point within a millimetre (docs/export.md, "Coordinates").
#include <string>

#include "geo/geo_reference.h"

namespace uav::geo {

/// Rounding to 1e-8 degree moves a latitude by at most 0.5e-8 degree, 0.56 mm (a degree of
/// latitude is at most 111.7 km long, at the poles), and a longitude by at most as much (less
/// away from the equator): a printed point lies within 0.79 mm of the exact one. With 7
/// decimals it would be 7.9 mm.
inline constexpr int kDegreeDecimals = 8;

/// deg rounded to kDegreeDecimals.
double printedDegrees(double deg);
/// Both coordinates rounded to kDegreeDecimals.
LatLon printed(const LatLon& p);
/// deg in fixed notation with kDegreeDecimals, trailing zeros dropped: "20.12345678", "-18",
/// never an exponent (KML's coordinates).
std::string degreesText(double deg);

}  // namespace uav::geo

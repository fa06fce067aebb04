#include "geo/geodesic.h"

#include <GeographicLib/Constants.hpp>
#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/GeodesicLine.hpp>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace uav::geo {

namespace {

const GeographicLib::Geodesic& wgs84() {
  return GeographicLib::Geodesic::WGS84();
}

double radians(double deg) {
  return deg * std::numbers::pi / 180.0;
}

}  // namespace

double geodesicDistanceM(const LatLon& a, const LatLon& b) {
  double s12 = 0;
  wgs84().Inverse(a.latDeg, a.lonDeg, b.latDeg, b.lonDeg, s12);
  return s12;
}

double geodesicLengthM(const std::vector<LatLon>& line) {
  double sum = 0;
  for (size_t i = 1; i < line.size(); ++i) sum += geodesicDistanceM(line[i - 1], line[i]);
  return sum;
}

LatLon geodesicDestination(const LatLon& from, double azimuthDeg, double distanceM) {
  LatLon to;
  wgs84().Direct(from.latDeg, from.lonDeg, azimuthDeg, distanceM, to.latDeg, to.lonDeg);
  return to;
}

double distanceToGeodesicSegmentM(const LatLon& p, const LatLon& a, const LatLon& b) {
  const GeographicLib::GeodesicLine line =
      wgs84().InverseLine(a.latDeg, a.lonDeg, b.latDeg, b.lonDeg);
  const double length = line.Distance();
  if (!(length > 0)) return geodesicDistanceM(p, a);
  // Newton on the along-track position s: from the point at s, the geodesic to p makes an
  // angle alpha with the line; on a sphere of the Earth's mean radius the foot of the
  // perpendicular lies atan2(sin(d/R) cos(alpha), cos(d/R)) R further on. At the foot alpha is
  // 90 degrees exactly (the first variation of length), so the steps converge on the ellipsoid
  // too, by about the flattening each step.
  constexpr double kRadius = 6371008.8;  // m, the mean radius of WGS84
  double s = 0;
  for (int step = 0; step < 50; ++step) {
    double lat = 0, lon = 0, lineAzimuth = 0;
    line.Position(s, lat, lon, lineAzimuth);
    double d = 0, toP = 0, atP = 0;
    wgs84().Inverse(lat, lon, p.latDeg, p.lonDeg, d, toP, atP);
    const double alpha = radians(toP - lineAzimuth);
    const double move =
        kRadius * std::atan2(std::sin(d / kRadius) * std::cos(alpha), std::cos(d / kRadius));
    // Past the ends the nearest point of the segment is an end; the line beyond them only
    // serves to find which.
    s = std::clamp(s + move, -length, 2.0 * length);
    if (std::abs(move) < 1e-4) break;
  }
  if (s <= 0) return geodesicDistanceM(p, a);
  if (s >= length) return geodesicDistanceM(p, b);
  double lat = 0, lon = 0;
  line.Position(s, lat, lon);
  return geodesicDistanceM(p, {lat, lon});
}

int circleVertexCount(double radiusM) {
  // A chord spanning the angle 2 pi / n of a circle of radius r sags r (1 - cos(pi / n)). A
  // tenth of the sag is kept for what the exports add: vertices printed to 8 decimals, edges
  // straight in longitude and latitude rather than chords.
  const double sag = 0.9 * kCircleSagM;
  if (!(radiusM > sag)) return kCircleMinVertices;
  const double n = std::ceil(std::numbers::pi / std::acos(1.0 - sag / radiusM));
  return int(std::clamp(n, double(kCircleMinVertices), double(kCircleMaxVertices)));
}

std::vector<LatLon> geodesicCircle(const LatLon& centre, double radiusM) {
  const int n = circleVertexCount(radiusM);
  std::vector<LatLon> ring;
  ring.reserve(n + 1);
  // Azimuths run clockwise from north: 90 degrees (east) down through 0 (north) is
  // counterclockwise on the map, RFC 7946's winding for an outer ring.
  for (int i = 0; i < n; ++i)
    ring.push_back(geodesicDestination(centre, 90.0 - 360.0 * i / n, radiusM));
  ring.push_back(ring.front());
  return ring;
}

}  // namespace uav::geo

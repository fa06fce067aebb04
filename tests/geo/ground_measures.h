#pragma once
// Measures on the ground for the geo tests, taken with GeographicLib directly (not with the
// code under test): geodesic distances, the distance from a point to a geodesic leg (a
// golden-section search along it) and from a point to a polyline of short segments.
#include <GeographicLib/AzimuthalEquidistant.hpp>
#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/GeodesicLine.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <vector>

namespace uav::test {

struct Place {
  double lat = 0;
  double lon = 0;
};

/// [longitude, latitude] of a GeoJSON position.
inline Place placeOf(const nlohmann::json& position) {
  return {position.at(1).get<double>(), position.at(0).get<double>()};
}

inline double groundDistanceM(const Place& a, const Place& b) {
  double s = 0;
  GeographicLib::Geodesic::WGS84().Inverse(a.lat, a.lon, b.lat, b.lon, s);
  return s;
}

/// Where p is nearest to the geodesic leg from a to b: its distance from it, m, and how far
/// along the leg the nearest point is, m.
struct LegFoot {
  double distanceM = 0;
  double alongM = 0;
};

/// By a golden-section search of the distance along the leg (which has one minimum on a leg
/// of less than half the Earth), to 1e-6 m.
inline LegFoot footOnLeg(const Place& p, const Place& a, const Place& b) {
  const GeographicLib::GeodesicLine line =
      GeographicLib::Geodesic::WGS84().InverseLine(a.lat, a.lon, b.lat, b.lon);
  auto at = [&](double s) {
    Place q;
    line.Position(s, q.lat, q.lon);
    return groundDistanceM(p, q);
  };
  const double phi = (std::sqrt(5.0) - 1.0) / 2.0;
  double lo = 0, hi = line.Distance();
  double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
  double f1 = at(x1), f2 = at(x2);
  while (hi - lo > 1e-6) {
    if (f1 < f2) {
      hi = x2, x2 = x1, f2 = f1, x1 = hi - phi * (hi - lo), f1 = at(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2, x2 = lo + phi * (hi - lo), f2 = at(x2);
    }
  }
  LegFoot foot{at(0.5 * (lo + hi)), 0.5 * (lo + hi)};
  if (const double d = at(0.0); d < foot.distanceM) foot = {d, 0.0};
  if (const double d = at(line.Distance()); d < foot.distanceM) foot = {d, line.Distance()};
  return foot;
}

/// The distance from the origin to the segment from a to b of the plane (m, [x, y]).
inline double planeDistanceToSegment(const std::array<double, 2>& a,
                                     const std::array<double, 2>& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1], len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? std::clamp(-(a[0] * dx + a[1] * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(a[0] + t * dx, a[1] + t * dy);
}

/// The least distance from q to the segment from a to b of a polyline, the segment short (a
/// few km): measured in the azimuthal equidistant projection about q, which keeps every
/// distance from q (and bends a km-long segment by far less than a micrometre).
inline double distanceToShortSegmentM(const Place& q, const Place& a, const Place& b) {
  const GeographicLib::AzimuthalEquidistant aeqd(GeographicLib::Geodesic::WGS84());
  auto project = [&](const Place& p) {
    double x = 0, y = 0, azi = 0, rk = 0;
    aeqd.Forward(q.lat, q.lon, p.lat, p.lon, x, y, azi, rk);
    return std::array<double, 2>{x, y};
  };
  return planeDistanceToSegment(project(a), project(b));
}

}  // namespace uav::test

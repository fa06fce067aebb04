#pragma once
/// Geodesics on WGS84 (GeographicLib): distances, lengths, circles and the distance from a point
/// to a geodesic segment, so that what the exports draw holds on the ground (docs/export.md).
#include <vector>

#include "geo/geo_reference.h"

namespace uav::geo {

/// The geodesic distance between a and b, m.
double geodesicDistanceM(const LatLon& a, const LatLon& b);

/// The sum of the geodesic distances between consecutive points of line, m.
double geodesicLengthM(const std::vector<LatLon>& line);

/// The point distanceM along the geodesic that leaves `from` at azimuthDeg (clockwise from
/// north).
LatLon geodesicDestination(const LatLon& from, double azimuthDeg, double distanceM);

/// The shortest geodesic distance from p to the geodesic segment from a to b, m: to the foot of
/// the perpendicular geodesic from p when it falls between a and b, else to the nearer end.
/// Found by Newton steps along the segment's geodesic, converged to 0.1 mm.
double distanceToGeodesicSegmentM(const LatLon& p, const LatLon& a, const LatLon& b);

/// How far a circle polygon's straight edges may sag inside its circle, m.
inline constexpr double kCircleSagM = 1.0;
/// The fewest and the most vertices of a circle polygon.
inline constexpr int kCircleMinVertices = 72;
inline constexpr int kCircleMaxVertices = 4096;

/// The vertices of a circle of radiusM, enough that a chord sags at most kCircleSagM inside
/// it (between kCircleMinVertices and kCircleMaxVertices; the most keep the sag within 1 m up
/// to a radius of 3,000 km).
int circleVertexCount(double radiusM);

/// The geodesic circle of radiusM about centre: every vertex radiusM from it along a geodesic
/// (GeographicLib's Direct), counterclockwise from due east, closed (the first point repeated).
std::vector<LatLon> geodesicCircle(const LatLon& centre, double radiusM);

}  // namespace uav::geo

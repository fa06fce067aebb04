#pragma once
/// A run exported for GIS and autopilot tools (docs/export.md): GeoJSON (RFC 7946), KML for
/// Google Earth, and a QGroundControl mission (.plan) of waypoints along the track.
#include <string>
#include <vector>

#include "geo/geo_reference.h"
#include "geo/run_record.h"
#include "geo/team_record.h"

namespace uav::geo {

/// GeoJSON: the flown track and every plan as LineStrings (reason, time, costs, plane and
/// geodesic lengths as properties), each threat lifetime as a Point (feature id "R7", "R7#2"
/// for a second lifetime) with its kill zone or engagement range as a geodesic circle
/// (Polygon), targets, their moves and the hits as Points. Coordinates [longitude, latitude]
/// in degrees to 8 decimals (within 0.79 mm). One feature a line.
std::string exportGeoJson(const RunRecord& run, const GeoReference& geo);

/// KML 2.2: the same features as Placemarks, their properties typed (a Schema per kind), the
/// threats' lifetimes as TimeSpans and the moves and hits as TimeStamps, styled like the
/// figures (green initial, red replanned plans, the flown track, translucent red kill zones).
std::string exportKml(const RunRecord& run, const GeoReference& geo);

/// A team's run as one GeoJSON FeatureCollection: each UAV's flown track, plans and hits, as a
/// lone UAV's, with the UAV's id as the property `uav` (and its `status` on its flown track);
/// then the threats, targets and their moves once.
std::string exportGeoJson(const TeamRecord& team, const GeoReference& geo);

/// A team's run as one KML Document: a Folder per UAV, named by its id, holding its flown
/// track, plans and hits (typed as the GeoJSON's, `uav` among them); then the threats, targets
/// and their moves once, outside the folders.
std::string exportKml(const TeamRecord& team, const GeoReference& geo);

struct QgcOptions {
  double altitudeM = 100.0;   ///< of every waypoint, above the home position
  double toleranceM = 50.0;   ///< the track lies within this of the waypoints' geodesic legs
  bool plannedTrack = false;  ///< the first plan instead of the flown track
};

/// Douglas-Peucker in the plane: the indices of the points kept, so that every point of `line`
/// lies within `toleranceKm` of the polyline through the kept ones (the first and last always
/// kept).
std::vector<size_t> thin(const std::vector<planner::Vec2>& line, double toleranceKm);

/// Douglas-Peucker on WGS84: the indices of the points kept, so that every point of `line`
/// lies within `toleranceM` (geodesic distance) of the geodesic between the kept points before
/// and after it (the first and last always kept).
std::vector<size_t> thinGeodesic(const std::vector<LatLon>& line, double toleranceM);

/// A QGroundControl .plan (fileType "Plan", mission version 2): the track mapped to the ground
/// and thinned to waypoints (MAV_CMD_NAV_WAYPOINT, 16) by thinGeodesic, so that an autopilot
/// flying geodesic legs between them keeps within the tolerance of the mapped track; at an
/// altitude, home at the start. `waypoints` gets their count.
std::string exportQgcPlan(const RunRecord& run, const GeoReference& geo, const QgcOptions& options,
                          size_t& waypoints);

}  // namespace uav::geo

#pragma once
/// The battlefield on the Earth: km east and north of a scenario's `geo.origin_deg` to WGS84
/// latitude and longitude and back (docs/scenario-format.md, "geo"), by the azimuthal
/// equidistant projection centred at the origin: the local tangent plane near it, exact in both
/// directions far from it.
#include <memory>

#include "scenario/scenario.h"

namespace uav::geo {

struct LatLon {
  double latDeg = 0.0;
  double lonDeg = 0.0;
};

class GeoReference {
 public:
  explicit GeoReference(const sim::GeoSpec& origin);
  ~GeoReference();
  GeoReference(GeoReference&&) noexcept;
  GeoReference& operator=(GeoReference&&) noexcept;

  LatLon toLatLon(const planner::Vec2& km) const;
  planner::Vec2 toKm(const LatLon& p) const;
  /// The ground length, km, of a km of the plane at `km` across the direction from the origin
  /// (GeographicLib's reciprocal azimuthal scale; along that direction it is a km): 1 at the
  /// origin, less away from it; on a sphere sin(c) / c, c the angle from the origin.
  double acrossScale(const planner::Vec2& km) const;
  const sim::GeoSpec& origin() const { return origin_; }

 private:
  struct Impl;
  sim::GeoSpec origin_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace uav::geo

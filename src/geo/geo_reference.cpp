#include "geo/geo_reference.h"

#include <GeographicLib/AzimuthalEquidistant.hpp>
#include <GeographicLib/Geodesic.hpp>

namespace uav::geo {

struct GeoReference::Impl {
  GeographicLib::AzimuthalEquidistant projection{GeographicLib::Geodesic::WGS84()};
};

GeoReference::GeoReference(const sim::GeoSpec& origin)
    : origin_(origin), impl_(std::make_unique<Impl>()) {}
GeoReference::~GeoReference() = default;
GeoReference::GeoReference(GeoReference&&) noexcept = default;
GeoReference& GeoReference::operator=(GeoReference&&) noexcept = default;

LatLon GeoReference::toLatLon(const planner::Vec2& km) const {
  LatLon p;
  double azimuth = 0, scale = 0;
  impl_->projection.Reverse(origin_.latDeg, origin_.lonDeg, km.x() * 1000.0, km.y() * 1000.0,
                            p.latDeg, p.lonDeg, azimuth, scale);
  return p;
}

double GeoReference::acrossScale(const planner::Vec2& km) const {
  double lat = 0, lon = 0, azimuth = 0, rk = 0;
  impl_->projection.Reverse(origin_.latDeg, origin_.lonDeg, km.x() * 1000.0, km.y() * 1000.0, lat,
                            lon, azimuth, rk);
  return rk;
}

planner::Vec2 GeoReference::toKm(const LatLon& p) const {
  double x = 0, y = 0, azimuth = 0, scale = 0;
  impl_->projection.Forward(origin_.latDeg, origin_.lonDeg, p.latDeg, p.lonDeg, x, y, azimuth,
                            scale);
  return {x / 1000.0, y / 1000.0};
}

}  // namespace uav::geo

#pragma once
/// The known threats of a battlefield: radars with a kill zone and surface-to-air missile sites.
#include <cmath>
#include <string>
#include <vector>

#include "planner/geometry.h"

namespace uav::planner {

/// A radar. Inside its kill radius the UAV is detected and destroyed (paper section 3.1.1).
struct Radar {
  std::string id;
  Vec2 position{0.0, 0.0};  ///< km
  double killRadius = 0.0;  ///< r0, km
  double gain = 1.0;        ///< multiplies 1/d^4 in the radar cost, km^4
};

/// How far a point `distance` km from a radar lies outside its kill zone, km (< 0 inside). A
/// radar of kill radius 0 (or a removed one, -inf) has no kill zone: +inf, so it is flown past
/// or over like a SAM site and costs only its threat term. Every kill-zone test goes through
/// here, so that a zero radius means the same everywhere (a UAV starting on such a radar is not
/// enclosed by a zone of no area).
inline double killMargin(double distance, double killRadius) {
  return killRadius > 0.0 ? distance - killRadius : INFINITY;
}

/// A surface-to-air missile site (paper section 3.1.2).
struct SamSite {
  std::string id;
  Vec2 position{0.0, 0.0};      ///< km
  double relativeHeight = 0.0;  ///< dh, the UAV's height above the site, km
  double gain = 1.0;            ///< K in equation (2), dimensionless
  double range = 0.0;           ///< engagement range, km: drawn, and repels the APF connectors
};

/// Radar r's term of equation (1) at q: gain / d^4, d the distance to the radar (+infinity on it).
inline double radarTerm(const Radar& r, const Vec2& q) {
  const double d2 = (q - r.position).squaredNorm();
  return r.gain / (d2 * d2);
}

/// SAM site s's term of equation (2) at q: K dh / d, d the 3-D slant distance to the site
/// (0 on a site of dh = 0, where d = 0).
inline double samTerm(const SamSite& s, const Vec2& q) {
  const double slant = std::hypot((q - s.position).norm(), s.relativeHeight);
  return slant > 0.0 ? s.gain * s.relativeHeight / slant : 0.0;
}

/// Radars and SAM sites in a battlefield rectangle. A plain value: the planner copies it.
struct ThreatField {
  Rect battlefield;
  std::vector<Radar> radars;
  std::vector<SamSite> sams;

  size_t threatCount() const { return radars.size() + sams.size(); }
  /// Position of threat i, radars first then SAM sites (the Voronoi generator order).
  Vec2 threatPosition(size_t i) const {
    return i < radars.size() ? radars[i].position : sams[i - radars.size()].position;
  }
  /// A threat's id as a Voronoi generator (RoadmapEdge::generatorA): radar i is i, SAM site j
  /// is kSamGenerator + j. Ordered as the threat indices are, but a SAM site's id stays put when
  /// a radar is added or withdrawn, so a threat change renumbers no generator.
  static constexpr uint32_t kSamGenerator = 1u << 31;
  uint32_t generatorOf(size_t threat) const {
    return threat < radars.size() ? static_cast<uint32_t>(threat)
                                  : kSamGenerator + static_cast<uint32_t>(threat - radars.size());
  }
  size_t threatOfGenerator(uint32_t generator) const {
    return generator < kSamGenerator ? generator : radars.size() + (generator - kSamGenerator);
  }
  Vec2 generatorPosition(uint32_t generator) const {
    return generator < kSamGenerator ? radars[generator].position
                                     : sams[generator - kSamGenerator].position;
  }
  /// Smallest (distance to radar - r0) over all radars from the segment [a, b], km.
  /// Negative inside a kill zone; +infinity without radars.
  double radarMargin(const Vec2& a, const Vec2& b) const;
  /// Smallest (distance to radar - r0) from the point p, km.
  double radarMargin(const Vec2& p) const { return radarMargin(p, p); }
  /// Smallest radar margin along a polyline, km.
  double radarMargin(const Polyline& line) const;
  /// True when p lies strictly inside some radar's kill zone.
  bool inKillZone(const Vec2& p) const { return radarMargin(p) < 0.0; }
};

}  // namespace uav::planner

#include "planner/threat_field.h"

#include <limits>

namespace uav::planner {

double ThreatField::radarMargin(const Vec2& a, const Vec2& b) const {
  double margin = std::numeric_limits<double>::infinity();
  for (const Radar& r : radars) {
    margin = std::min(margin, killMargin(distancePointSegment(a, b, r.position), r.killRadius));
  }
  return margin;
}

double ThreatField::radarMargin(const Polyline& line) const {
  if (line.size() == 1) return radarMargin(line.front());
  double margin = std::numeric_limits<double>::infinity();
  for (size_t i = 1; i < line.size(); ++i)
    margin = std::min(margin, radarMargin(line[i - 1], line[i]));
  return margin;
}

}  // namespace uav::planner

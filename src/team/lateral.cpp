#include "team/lateral.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "team/path_along.h"

namespace uav::team {

using planner::Polyline;
using planner::Vec2;

Polyline sidestepPath(const Polyline& path, const Vec2& position, double fromKm, double atKm,
                      int side, double offsetKm) {
  const double length = planner::polylineLength(path);
  const double leave = std::max(fromKm, atKm - 2.0 * offsetKm);
  const double rejoin = std::min(length, atKm + 2.0 * offsetKm);
  const Vec2 d = directionAlong(path, atKm);
  const Vec2 aside = pointAlong(path, atKm) + side * offsetKm * Vec2(-d.y(), d.x());
  Polyline out{position};
  auto add = [&out](const Vec2& p) {
    if ((p - out.back()).norm() > 1e-9) out.push_back(p);
  };
  // The path's vertices between where the UAV is and where it leaves, then the step aside.
  double arc = 0.0;
  for (size_t i = 1; i < path.size(); ++i) {
    arc += (path[i] - path[i - 1]).norm();
    if (arc > fromKm && arc < leave) add(path[i]);
  }
  if (leave > fromKm) add(pointAlong(path, leave));  // else it steps aside from where it is
  add(aside);
  add(pointAlong(path, rejoin));
  arc = 0.0;
  for (size_t i = 1; i < path.size(); ++i) {
    arc += (path[i] - path[i - 1]).norm();
    if (arc > rejoin) add(path[i]);
  }
  return out;
}

std::vector<Vec2> asidePlaces(const Vec2& position, double headingRad,
                              const std::vector<double>& distancesKm, int directions) {
  std::vector<Vec2> out;
  const double h = std::isnan(headingRad) ? 0.0 : headingRad;
  for (double r : distancesKm) {
    for (int k = 0; k < directions; ++k) {
      // 0, +1, -1, +2, -2, ... steps of the circle from straight ahead.
      const int step = (k + 1) / 2 * (k % 2 == 1 ? 1 : -1);
      const double a = h + step * 2.0 * std::numbers::pi / directions;
      out.push_back(position + r * Vec2(std::cos(a), std::sin(a)));
    }
  }
  return out;
}

}  // namespace uav::team

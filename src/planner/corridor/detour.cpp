#include "planner/corridor/detour.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace uav::planner {

namespace {

double cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

std::optional<Polyline> detourPath(const Vec2& u, const Vec2& v, const Vec2& centre, double radius,
                                   bool discOnLeft, double maxArcStepRad) {
  const Vec2 uv = v - u;
  const double side = cross(uv, centre - u);  // > 0: the centre lies left of u -> v
  const bool straightOnSide = discOnLeft ? side > 0.0 : side < 0.0;
  if (straightOnSide && distancePointSegment(u, v, centre) > radius) return Polyline{u, v};

  const double du = (u - centre).norm(), dv = (v - centre).norm();
  if (!(du > radius) || !(dv > radius)) return std::nullopt;
  // With the centre on the left the path goes round it counter-clockwise (angles increase).
  const double s = discOnLeft ? 1.0 : -1.0;
  const double phiU = std::atan2(u.y() - centre.y(), u.x() - centre.x());
  const double phiV = std::atan2(v.y() - centre.y(), v.x() - centre.x());
  const double thetaU = phiU + s * std::acos(radius / du);  // where the tangent from u touches
  const double thetaV = phiV - s * std::acos(radius / dv);  // where the tangent to v touches
  double sweep = s * (thetaV - thetaU);                     // the arc, in the travel sense
  sweep = std::fmod(sweep, 2.0 * std::numbers::pi);
  if (sweep < 0.0) sweep += 2.0 * std::numbers::pi;
  // A sweep near a full turn means u and v see each other past the disc on the other side only:
  // a path round the disc on this side would circle it; there is no such shortest path.
  if (sweep > 2.0 * std::numbers::pi - 1e-9) return std::nullopt;

  Polyline out{u};
  auto onCircle = [&](double theta, double r) {
    return Vec2(centre + r * Vec2(std::cos(theta), std::sin(theta)));
  };
  out.push_back(onCircle(thetaU, radius));
  const int n = ceilCount(sweep / std::max(maxArcStepRad, 1e-3), 1, 1 << 20);
  const double step = sweep / n;
  const double outer = radius / std::cos(0.5 * step);  // vertices where adjacent tangents meet
  for (int i = 1; i <= n; ++i) out.push_back(onCircle(thetaU + s * (i - 0.5) * step, outer));
  out.push_back(onCircle(thetaV, radius));
  out.push_back(v);
  // Drop repeated points (a tangent of zero length when u or v lies on the circle).
  Polyline clean;
  for (const Vec2& p : out)
    if (clean.empty() || (p - clean.back()).norm() > 1e-12 * std::max(1.0, radius))
      clean.push_back(p);
  return clean;
}

}  // namespace uav::planner

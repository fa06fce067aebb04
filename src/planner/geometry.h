#pragma once
/// Plane geometry shared by the planner: points in km, segments, the battlefield rectangle.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "planner/float_to_int.h"

namespace uav::planner {

/// A point or vector in the flight plane, km.
using Vec2 = Eigen::Vector2d;
/// An open polyline of points, km.
using Polyline = std::vector<Vec2>;

/// Axis-aligned battlefield rectangle, km.
struct Rect {
  Vec2 min{0.0, 0.0};
  Vec2 max{4000.0, 4000.0};

  bool contains(const Vec2& p) const {
    return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
  }
  /// contains(p) with `slack` km to spare on every side.
  bool contains(const Vec2& p, double slack) const {
    return p.x() >= min.x() - slack && p.x() <= max.x() + slack && p.y() >= min.y() - slack &&
           p.y() <= max.y() + slack;
  }
  double width() const { return max.x() - min.x(); }
  double height() const { return max.y() - min.y(); }
  double diagonal() const { return (max - min).norm(); }
  /// Rounding's share of this field, km: two points closer than this are one, a point this far
  /// outside is inside. 1e-9 of the diagonal (at least 1e-9 km), so that every such test scales
  /// with the field; 0 for a field whose size is not finite.
  double tolerance() const {
    const double d = diagonal();
    return std::isfinite(d) ? 1e-9 * std::max(1.0, d) : 0.0;
  }
};

/// Point of segment [a, b] nearest to p.
inline Vec2 closestPointOnSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return a;
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

/// True distance from p to the segment [a, b], km (not only at sample points).
inline double distancePointSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return (p - closestPointOnSegment(a, b, p)).norm();
}

/// Length of a polyline, km.
inline double polylineLength(const Polyline& line) {
  double length = 0.0;
  for (size_t i = 1; i < line.size(); ++i) length += (line[i] - line[i - 1]).norm();
  return length;
}

/// Clips the parametric line p(t) = origin + t * dir, t in [t0, t1], to the rectangle
/// (Liang-Barsky). Returns false when nothing is left; otherwise narrows [t0, t1].
inline bool clipToRect(const Rect& rect, const Vec2& origin, const Vec2& dir, double& t0,
                       double& t1) {
  const double p[4] = {-dir.x(), dir.x(), -dir.y(), dir.y()};
  const double q[4] = {origin.x() - rect.min.x(), rect.max.x() - origin.x(),
                       origin.y() - rect.min.y(), rect.max.y() - origin.y()};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;  // parallel and outside this slab
      continue;
    }
    const double r = q[i] / p[i];
    if (p[i] < 0.0) {
      if (r > t1) return false;
      t0 = std::max(t0, r);
    } else {
      if (r < t0) return false;
      t1 = std::min(t1, r);
    }
  }
  return t0 <= t1;
}

/// Wraps an angle to (-pi, pi], rad.
inline double wrapAngle(double a) {
  constexpr double kPi = std::numbers::pi, kTwoPi = 2.0 * std::numbers::pi;
  // Within a turn either way (every heading change of an APF walk) remainder's result without
  // its call (a tenth of a replan): it subtracts n turns, n the nearest integer to a / 2 pi,
  // here -1, 0 or 1 (0 at a tie, |a| = pi), and a -+ 2 pi is then exact, as remainder's
  // result always is (tests/planner/geometry_helpers_test.cpp holds the two equal).
  if (std::abs(a) < kTwoPi)
    a = a > kPi ? a - kTwoPi : (a < -kPi ? a + kTwoPi : a);
  else
    a = std::remainder(a, kTwoPi);
  return a <= -kPi ? a + kTwoPi : a;
}

}  // namespace uav::planner

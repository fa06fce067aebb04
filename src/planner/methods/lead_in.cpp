#include "planner/methods/lead_in.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace uav::planner {
namespace {

double headingOf(const Vec2& d) {
  return std::atan2(d.y(), d.x());
}

/// The path with a vertex at arc length s (or the next vertex, when it lies within s / 2 of
/// that point: the lead must not leave a stub of a segment before a corner), and its index.
std::pair<Polyline, size_t> withVertexAt(const Polyline& path, double s) {
  double acc = 0.0;
  for (size_t i = 1; i < path.size(); ++i) {
    const double len = (path[i] - path[i - 1]).norm();
    if (acc + len >= s) {
      if (acc + len - s < 0.5 * s || len <= 0.0) return {path, i};
      Polyline out(path.begin(), path.begin() + static_cast<long>(i));
      out.push_back(path[i - 1] + ((s - acc) / len) * (path[i] - path[i - 1]));
      out.insert(out.end(), path.begin() + static_cast<long>(i), path.end());
      return {out, i};
    }
    acc += len;
  }
  return {path, path.size() - 1};
}

}  // namespace

/// The turn rate vertex i asks for, rad/km (see maxTurnPerKm).
double vertexTurnRate(const Polyline& path, size_t i) {
  const Vec2 a = path[i] - path[i - 1], b = path[i + 1] - path[i];
  const double la = a.norm(), lb = b.norm();
  if (la <= 0.0 || lb <= 0.0) return 0.0;
  const double turn = std::abs(wrapAngle(headingOf(b) - headingOf(a)));
  // A corner flown on a circle of radius rho needs rho tan(turn / 2) of each side; a side
  // shared with the next corner offers half its length, a side ending the path all of it.
  const double room = std::min(i == 1 ? la : 0.5 * la, i + 2 == path.size() ? lb : 0.5 * lb);
  return std::tan(0.5 * std::min(turn, std::numbers::pi - 1e-12)) / room;
}

double maxTurnPerKm(const Polyline& path) {
  double worst = 0.0;
  for (size_t i = 1; i + 1 < path.size(); ++i) worst = std::max(worst, vertexTurnRate(path, i));
  return worst;
}

Polyline withLeadIn(const Polyline& path, double heading, double maxTurn,
                    const std::function<bool(const Polyline&)>& safe) {
  if (std::isnan(heading) || path.size() < 2 || !(maxTurn > 0.0)) return path;
  const Vec2 s = path.front();
  const double first = headingOf(path[1] - path[0]);
  if (std::abs(wrapAngle(first - heading)) < 1e-6) return path;

  const double radius = 1.1 / maxTurn;
  const double length = polylineLength(path);
  const Vec2 along(std::cos(heading), std::sin(heading));
  for (double reach = 2.0 * radius; reach <= 0.5 * length; reach *= 2.0) {
    const auto [joined, vertex] = withVertexAt(path, reach);
    if (vertex + 1 >= joined.size()) break;  // the join would be the goal itself
    const Vec2 q = joined[vertex];
    Polyline bestLead;
    double bestLength = INFINITY;
    for (double dir : {1.0, -1.0}) {  // +1: turn left (counter-clockwise round the centre)
      const Vec2 centre = s + dir * radius * Vec2(-along.y(), along.x());
      const Vec2 cq = q - centre;
      const double dq = cq.norm();
      if (dq <= radius) continue;
      // Leaving the circle along the tangent towards q: for a left turn the tangent point is at
      // angle(q) - acos(r / |cq|), for a right turn at angle(q) + acos(r / |cq|).
      const double thetaS = headingOf(s - centre);
      const double thetaT = headingOf(cq) - dir * std::acos(radius / dq);
      double sweep = std::fmod(dir * (thetaT - thetaS), 2.0 * std::numbers::pi);
      if (sweep < 0.0) sweep += 2.0 * std::numbers::pi;
      // The arc as a polygon circumscribed about the circle: every side is tangent to it, so the
      // turn per km along it is 1 / radius.
      Polyline lead{s};
      const int n = ceilCount(sweep / 0.25, 1, 1 << 20);
      const double step = sweep / n;
      const double outer = radius / std::cos(0.5 * step);
      for (int i = 1; i <= n; ++i) {
        const double a = thetaS + dir * (i - 0.5) * step;
        lead.push_back(centre + outer * Vec2(std::cos(a), std::sin(a)));
      }
      // The tangent point lies on the line from the last vertex to q: not a vertex.
      lead.push_back(q);
      // The join at q, with the path's next vertices after it, must be flyable too.
      Polyline check = lead;
      for (size_t i = vertex + 1; i < joined.size() && i <= vertex + 2; ++i)
        check.push_back(joined[i]);
      bool flyable = true;
      for (size_t i = lead.size() - 2; i + 1 < check.size() && i < lead.size(); ++i)
        flyable = flyable && vertexTurnRate(check, i) <= maxTurn;
      if (!flyable) continue;
      const double leadLength = polylineLength(lead);
      if (leadLength < bestLength && safe(lead)) {
        bestLength = leadLength;
        bestLead = std::move(lead);
      }
    }
    if (!bestLead.empty()) {
      Polyline out = bestLead;
      out.insert(out.end(), joined.begin() + static_cast<long>(vertex) + 1, joined.end());
      return out;
    }
  }
  return path;
}

}  // namespace uav::planner

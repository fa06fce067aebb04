#pragma once
/// Positions along a polyline by arc length, for following and predicting a UAV's way.
#include <algorithm>

#include "planner/geometry.h"

namespace uav::team {

/// The point at arc length `arc` along `path` (its first point before 0, its end beyond it).
inline planner::Vec2 pointAlong(const planner::Polyline& path, double arc) {
  for (size_t i = 1; i < path.size(); ++i) {
    const double len = (path[i] - path[i - 1]).norm();
    if (arc <= len)
      return path[i - 1] + (len > 0.0 ? std::max(arc, 0.0) / len : 0.0) * (path[i] - path[i - 1]);
    arc -= len;
  }
  return path.empty() ? planner::Vec2::Zero() : path.back();
}

/// The unit direction of flight at arc length `arc` (of the segment holding it); zero for a
/// path without length.
inline planner::Vec2 directionAlong(const planner::Polyline& path, double arc) {
  planner::Vec2 last = planner::Vec2::Zero();
  for (size_t i = 1; i < path.size(); ++i) {
    const planner::Vec2 d = path[i] - path[i - 1];
    const double len = d.norm();
    if (len <= 0.0) continue;
    last = d / len;
    if (arc <= len) return last;
    arc -= len;
  }
  return last;
}

/// The part of `path` from arc length `from` on.
inline planner::Polyline remainingPath(const planner::Polyline& path, double from) {
  planner::Polyline out;
  double arc = 0.0;
  for (size_t i = 1; i < path.size(); ++i) {
    const double len = (path[i] - path[i - 1]).norm();
    if (out.empty() && arc + len >= from) {
      const double t = len > 0.0 ? (from - arc) / len : 0.0;
      out.push_back(path[i - 1] + std::clamp(t, 0.0, 1.0) * (path[i] - path[i - 1]));
    }
    if (!out.empty()) out.push_back(path[i]);
    arc += len;
  }
  if (out.empty() && !path.empty()) out.push_back(path.back());
  return out;
}

}  // namespace uav::team

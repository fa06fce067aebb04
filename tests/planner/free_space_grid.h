#pragma once
// A test reference for connectivity: the 8-connected grid the comparison's grid A* searches
// (cell centres outside every kill zone, moves whose segment keeps outside, start and goal joined
// to their own cells' centres by straight segments), flooded from the start.
#include <cmath>
#include <vector>

#include "planner/threat_field.h"
#include "planner/threat_index.h"

namespace uav::planner::testing {

/// True when the grid of cells of about `cellKm` joins s to g safely.
inline bool gridConnects(const ThreatField& f, const Vec2& s, const Vec2& g, double cellKm) {
  const ThreatIndex index(f, 0.0);
  const Rect& r = f.battlefield;
  const int nx = std::max(1, static_cast<int>(std::lround(r.width() / cellKm)));
  const int ny = std::max(1, static_cast<int>(std::lround(r.height() / cellKm)));
  const double w = r.width() / nx, h = r.height() / ny;
  auto centre = [&](int x, int y) {
    return Vec2(r.min.x() + (x + 0.5) * w, r.min.y() + (y + 0.5) * h);
  };
  auto cellOf = [&](const Vec2& p) {
    const int x = std::clamp(static_cast<int>((p.x() - r.min.x()) / w), 0, nx - 1);
    const int y = std::clamp(static_cast<int>((p.y() - r.min.y()) / h), 0, ny - 1);
    return std::pair{x, y};
  };
  const auto [sx, sy] = cellOf(s);
  const auto [gx, gy] = cellOf(g);
  if (index.lethal(s, centre(sx, sy)) || index.lethal(g, centre(gx, gy))) return false;
  std::vector<char> seen(static_cast<size_t>(nx) * ny, 0);
  std::vector<std::pair<int, int>> stack{{sx, sy}};
  seen[static_cast<size_t>(sy) * nx + sx] = 1;
  while (!stack.empty()) {
    const auto [x, y] = stack.back();
    stack.pop_back();
    if (x == gx && y == gy) return true;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int X = x + dx, Y = y + dy;
        if ((dx == 0 && dy == 0) || X < 0 || Y < 0 || X >= nx || Y >= ny) continue;
        char& v = seen[static_cast<size_t>(Y) * nx + X];
        if (v || index.lethal(centre(x, y), centre(X, Y))) continue;
        v = 1;
        stack.push_back({X, Y});
      }
  }
  return false;
}

}  // namespace uav::planner::testing

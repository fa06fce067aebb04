#include "planner/methods/baseline/grid_search.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <queue>
#include <vector>

#include "planner/fine_cost.h"

namespace uav::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Open {
  double f;
  uint32_t cell;
  bool operator>(const Open& o) const { return f != o.f ? f > o.f : cell > o.cell; }
};

}  // namespace

GridResult planGrid(const ThreatField& field, const Vec2& start, const Vec2& goal, double k,
                    const GridOptions& options) {
  GridResult r;
  const Rect& box = field.battlefield;
  r.nx = roundedCount(box.width() / options.cellKm, 1, 1 << 30);
  r.ny = roundedCount(box.height() / options.cellKm, 1, 1 << 30);
  r.cellWidth = box.width() / r.nx;
  r.cellHeight = box.height() / r.ny;
  r.cells = static_cast<size_t>(r.nx) * static_cast<size_t>(r.ny);
  const int nx = r.nx, ny = r.ny;

  auto centre = [&](uint32_t c) {
    return Vec2(box.min.x() + (static_cast<double>(c % nx) + 0.5) * r.cellWidth,
                box.min.y() + (static_cast<double>(c / nx) + 0.5) * r.cellHeight);
  };
  auto cellOf = [&](const Vec2& p) {
    const int i = clampedCell((p.x() - box.min.x()) / r.cellWidth, nx);
    const int j = clampedCell((p.y() - box.min.y()) / r.cellHeight, ny);
    return static_cast<uint32_t>(j * nx + i);
  };
  auto cost = [&](const Vec2& a, const Vec2& b) {
    return moveCost(field, a, b, options.samPieceKm);
  };

  if (!box.contains(start) || !box.contains(goal)) {
    r.reason = "start or goal outside the battlefield";
    return r;
  }
  if (field.inKillZone(start) || field.inKillZone(goal)) {
    r.reason = "start or goal inside a kill zone";
    return r;
  }
  const uint32_t s = cellOf(start), g = cellOf(goal);
  const Vec2 sc = centre(s), gc = centre(g);
  const CostParts startJoin = cost(start, sc), goalJoin = cost(gc, goal);
  if (startJoin.lethal || goalJoin.lethal) {
    r.reason = "the join from the start or goal to its cell centre crosses a kill zone";
    return r;
  }

  // 0 unknown, 1 free, 2 blocked: a cell's centre is tested once, when first reached.
  std::vector<uint8_t> state(r.cells, 0);
  auto freeCell = [&](uint32_t c) {
    if (state[c] == 0) state[c] = field.radarMargin(centre(c)) > 0.0 ? 1 : 2;
    return state[c] == 1;
  };
  const double hk = options.astar ? (1.0 - k) : 0.0;
  auto h = [&](const Vec2& p) { return hk * (p - gc).norm(); };

  std::vector<double> dist(r.cells, kInf);
  std::vector<uint32_t> parent(r.cells, UINT32_MAX);
  std::vector<uint8_t> closed(r.cells, 0);
  std::priority_queue<Open, std::vector<Open>, std::greater<Open>> open;
  dist[s] = 0.0;
  open.push({h(sc), s});
  static constexpr int kDi[8] = {1, 1, 0, -1, -1, -1, 0, 1};
  static constexpr int kDj[8] = {0, 1, 1, 1, 0, -1, -1, -1};
  bool reached = false;
  while (!open.empty()) {
    const Open top = open.top();
    open.pop();
    const uint32_t c = top.cell;
    if (closed[c]) continue;
    closed[c] = 1;
    ++r.expanded;
    if (c == g) {
      reached = true;
      break;
    }
    const int ci = static_cast<int>(c % nx), cj = static_cast<int>(c / nx);
    const Vec2 p = centre(c);
    for (int m = 0; m < 8; ++m) {
      const int ni = ci + kDi[m], nj = cj + kDj[m];
      if (ni < 0 || nj < 0 || ni >= nx || nj >= ny) continue;
      const uint32_t n = static_cast<uint32_t>(nj * nx + ni);
      if (closed[n] || !freeCell(n)) continue;
      const Vec2 q = centre(n);
      const double w = cost(p, q).weighted(k);  // infinite when the move crosses a kill zone
      if (!std::isfinite(w)) continue;
      const double d = dist[c] + w;
      if (d < dist[n]) {
        dist[n] = d;
        parent[n] = c;
        open.push({d + h(q), n});
      }
    }
  }
  if (!reached) {
    r.reason = "no safe grid path between the start and goal cells";
    return r;
  }

  std::vector<uint32_t> cells;
  for (uint32_t c = g; c != UINT32_MAX; c = parent[c]) cells.push_back(c);
  std::reverse(cells.begin(), cells.end());
  r.path.push_back(start);
  for (uint32_t c : cells) {
    const Vec2 p = centre(c);
    if (r.path.back() != p) r.path.push_back(p);
  }
  if (r.path.back() != goal) r.path.push_back(goal);
  for (size_t i = 1; i < r.path.size(); ++i) r.cost += cost(r.path[i - 1], r.path[i]);
  r.total = r.cost.weighted(k);
  r.found = !r.cost.lethal;
  if (!r.found) r.reason = "internal: the grid path touches a kill zone";
  return r;
}

}  // namespace uav::planner

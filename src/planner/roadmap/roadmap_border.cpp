// The border of the battlefield as roadmap edges: where the Voronoi cells meet the border, the
// border itself is a corridor (a way along it can be the only one). Kept out of
// voronoi_roadmap.cpp, which is the CGAL translation unit.
#include "planner/roadmap/roadmap_border.h"

#include <algorithm>
#include <cmath>

namespace uav::planner {

VoronoiRoadmap withBorder(const VoronoiRoadmap& map, const Rect& r) {
  VoronoiRoadmap out = map;
  const double eps = r.tolerance();
  // Position along the perimeter, counter-clockwise from the lower-left corner, or -1 for a
  // point off the border.
  auto perimeter = [&](const Vec2& p) {
    if (std::abs(p.y() - r.min.y()) <= eps) return p.x() - r.min.x();
    if (std::abs(p.x() - r.max.x()) <= eps) return r.width() + (p.y() - r.min.y());
    if (std::abs(p.y() - r.max.y()) <= eps) return r.width() + r.height() + (r.max.x() - p.x());
    if (std::abs(p.x() - r.min.x()) <= eps) return 2 * r.width() + r.height() + (r.max.y() - p.y());
    return -1.0;
  };
  std::vector<std::pair<double, uint32_t>> onBorder;
  for (uint32_t i = 0; i < out.nodes.size(); ++i) {
    const double u = perimeter(out.nodes[i]);
    if (u >= 0.0) onBorder.push_back({u, i});
  }
  for (const Vec2& corner :
       {r.min, Vec2(r.max.x(), r.min.y()), r.max, Vec2(r.min.x(), r.max.y())}) {
    const double u = perimeter(corner);
    const bool known = std::any_of(onBorder.begin(), onBorder.end(), [&](const auto& b) {
      return (out.nodes[b.second] - corner).norm() <= eps;
    });
    if (known) continue;
    onBorder.push_back({u, static_cast<uint32_t>(out.nodes.size())});
    out.nodes.push_back(corner);
  }
  std::sort(onBorder.begin(), onBorder.end());
  for (size_t i = 0; i < onBorder.size(); ++i) {
    const uint32_t a = onBorder[i].second, b = onBorder[(i + 1) % onBorder.size()].second;
    if (a == b || (out.nodes[a] - out.nodes[b]).norm() <= eps) continue;
    out.edges.push_back({std::min(a, b), std::max(a, b), UINT32_MAX, UINT32_MAX});
  }
  return out;
}

}  // namespace uav::planner

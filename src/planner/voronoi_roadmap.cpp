// The only translation unit of the planner that includes CGAL: its headers cost tens of
// seconds to compile, so everything else sees the plain VoronoiRoadmap of the header.
#include "planner/voronoi_roadmap.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <tuple>

namespace uav::planner {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<uint32_t, Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, Tds>;

Vec2 toVec(const Kernel::Point_2& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y())}; }

/// A clipped Voronoi piece before node merging.
struct RawEdge {
  Vec2 p, q;
  uint32_t genA, genB;
};

/// Clips origin + t*dir, t in [t0, t1], to the battlefield; appends it when something is left.
void addClipped(const Rect& rect, const Vec2& origin, const Vec2& dir, double t0, double t1,
                uint32_t ga, uint32_t gb, std::vector<RawEdge>& out) {
  if (!clipToRect(rect, origin, dir, t0, t1)) return;
  out.push_back({origin + t0 * dir, origin + t1 * dir, std::min(ga, gb), std::max(ga, gb)});
}

/// Merges points closer than eps into one node. Sorting by x then sweeping makes the node ids
/// independent of CGAL's internal iteration order.
struct NodeMerger {
  double eps;
  std::vector<Vec2> points;

  std::vector<uint32_t> merge(std::vector<Vec2>& nodesOut) {
    std::vector<uint32_t> order(points.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](uint32_t i, uint32_t j) {
      return std::tie(points[i].x(), points[i].y(), i) < std::tie(points[j].x(), points[j].y(), j);
    });
    std::vector<uint32_t> nodeOf(points.size(), UINT32_MAX);
    for (size_t oi = 0; oi < order.size(); ++oi) {
      const uint32_t i = order[oi];
      if (nodeOf[i] != UINT32_MAX) continue;
      nodeOf[i] = static_cast<uint32_t>(nodesOut.size());
      nodesOut.push_back(points[i]);
      for (size_t oj = oi + 1; oj < order.size(); ++oj) {
        const uint32_t j = order[oj];
        if (points[j].x() - points[i].x() > eps) break;
        if (nodeOf[j] == UINT32_MAX && (points[j] - points[i]).norm() <= eps) nodeOf[j] = nodeOf[i];
      }
    }
    return nodeOf;
  }
};

}  // namespace

VoronoiRoadmap VoronoiRoadmap::build(const ThreatField& field) {
  VoronoiRoadmap map;
  const Rect& rect = field.battlefield;
  const size_t n = field.threatCount();

  // Insert in index order, so a duplicate position keeps the lowest threat index.
  Delaunay dt;
  for (size_t i = 0; i < n; ++i) {
    const Vec2 p = field.threatPosition(i);
    auto v = dt.insert(Kernel::Point_2(p.x(), p.y()));
    if (dt.number_of_vertices() > map.generatorCount) {
      v->info() = static_cast<uint32_t>(i);
      map.generatorCount = dt.number_of_vertices();
    }
  }
  if (dt.dimension() < 1) return map;  // 0 or 1 distinct generator: no bisector at all

  const double big = 4.0 * rect.diagonal() + 1.0;
  std::vector<RawEdge> raw;
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    const auto face = e->first;
    const int i = e->second;
    const auto va = face->vertex(Delaunay::cw(i));
    const auto vb = face->vertex(Delaunay::ccw(i));
    const uint32_t ga = va->info(), gb = vb->info();
    CGAL::Object dual = dt.dual(*e);
    Kernel::Segment_2 seg;
    Kernel::Ray_2 ray;
    Kernel::Line_2 line;
    if (CGAL::assign(seg, dual)) {
      const Vec2 p = toVec(seg.source()), q = toVec(seg.target());
      addClipped(rect, p, q - p, 0.0, 1.0, ga, gb, raw);
    } else if (CGAL::assign(ray, dual)) {
      const Vec2 p = toVec(ray.source());
      const Vec2 d = toVec(ray.point(1)) - p;
      addClipped(rect, p, d.normalized(), 0.0, big, ga, gb, raw);
    } else if (CGAL::assign(line, dual)) {
      const Vec2 p = toVec(line.point(0));
      const Vec2 d = (toVec(line.point(1)) - p).normalized();
      // Centre the parameter range on the point of the line nearest the field centre.
      const Vec2 c = 0.5 * (rect.min + rect.max);
      const Vec2 o = p + (c - p).dot(d) * d;
      addClipped(rect, o, d, -big, big, ga, gb, raw);
    }
  }

  // Merge endpoints: cocircular threats give Voronoi vertices that coincide up to rounding.
  NodeMerger merger{1e-9 * std::max(1.0, rect.diagonal()), {}};
  for (const RawEdge& r : raw) {
    merger.points.push_back(r.p);
    merger.points.push_back(r.q);
  }
  const std::vector<uint32_t> nodeOf = merger.merge(map.nodes);

  std::map<std::pair<uint32_t, uint32_t>, size_t> seen;
  std::vector<RoadmapEdge> edges;
  for (size_t k = 0; k < raw.size(); ++k) {
    uint32_t a = nodeOf[2 * k], b = nodeOf[2 * k + 1];
    if (a == b) continue;  // zero-length: cocircular generators, or clipped to a corner point
    if (a > b) std::swap(a, b);
    if (!seen.emplace(std::make_pair(a, b), edges.size()).second) continue;
    edges.push_back({a, b, raw[k].genA, raw[k].genB});
  }
  // Canonical edge order, independent of CGAL's iteration order.
  std::sort(edges.begin(), edges.end(), [](const RoadmapEdge& x, const RoadmapEdge& y) {
    return std::tie(x.a, x.b) < std::tie(y.a, y.b);
  });
  map.edges = std::move(edges);
  return map;
}

}  // namespace uav::planner

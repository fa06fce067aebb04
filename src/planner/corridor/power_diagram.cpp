// The second and last translation unit of the planner that includes CGAL (with
// voronoi_roadmap.cpp): its headers cost tens of seconds to compile.
#include "planner/corridor/power_diagram.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Regular_triangulation_face_base_2.h>
#include <CGAL/Regular_triangulation_vertex_base_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <limits>

namespace uav::planner {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase =
    CGAL::Triangulation_vertex_base_with_info_2<uint32_t, Kernel,
                                                CGAL::Regular_triangulation_vertex_base_2<Kernel>>;
using FaceBase = CGAL::Regular_triangulation_face_base_2<Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Regular = CGAL::Regular_triangulation_2<Kernel, Tds>;

/// A convex polygon whose side i (from v[i] to v[i + 1]) carries the tag `across[i]`.
struct TaggedPolygon {
  Polyline v;
  std::vector<int32_t> across;
};

/// Sutherland-Hodgman clip of a convex polygon by the half-plane n.x <= c; the new side on the
/// line gets `tag`. Vertices closer than `eps` to the previous one are dropped.
TaggedPolygon clip(const TaggedPolygon& in, const Vec2& n, double c, int32_t tag, double eps) {
  TaggedPolygon out;
  const size_t m = in.v.size();
  auto push = [&](const Vec2& p, int32_t t) {
    if (!out.v.empty() && (out.v.back() - p).norm() <= eps) {
      out.across.back() = t;  // the zero-length side vanishes; the later side's tag stays
      return;
    }
    out.v.push_back(p);
    out.across.push_back(t);
  };
  for (size_t i = 0; i < m; ++i) {
    const Vec2& p = in.v[i];
    const Vec2& q = in.v[(i + 1) % m];
    const double sp = n.dot(p) - c, sq = n.dot(q) - c;
    const bool pIn = sp <= 0.0, qIn = sq <= 0.0;
    if (pIn) push(p, in.across[i]);
    if (pIn != qIn) {
      const Vec2 x = p + (sp / (sp - sq)) * (q - p);
      push(x, pIn ? tag : in.across[i]);
    }
  }
  if (out.v.size() >= 2 && (out.v.front() - out.v.back()).norm() <= eps) {
    out.v.pop_back();
    out.across.pop_back();
  }
  if (out.v.size() < 3) return {};
  return out;
}

}  // namespace

PowerDiagram PowerDiagram::build(const ThreatField& field) {
  PowerDiagram d;
  d.battlefield = field.battlefield;
  for (size_t i = 0; i < field.radars.size(); ++i) {
    const Radar& r = field.radars[i];
    d.generators.push_back({r.position, std::max(r.killRadius, 0.0), static_cast<int32_t>(i), -1});
  }
  for (size_t j = 0; j < field.sams.size(); ++j)
    d.generators.push_back({field.sams[j].position, 0.0, -1, static_cast<int32_t>(j)});
  const Rect& rect = field.battlefield;
  if (d.generators.empty()) d.generators.push_back({0.5 * (rect.min + rect.max), 0.0, -1, -1});

  // Insert in index order; a generator that adds nothing (an exact duplicate) keeps no info,
  // so the lower index wins.
  Regular rt;
  std::vector<Regular::Vertex_handle> handles(d.generators.size());
  for (size_t i = 0; i < d.generators.size(); ++i) {
    const PowerGenerator& g = d.generators[i];
    const size_t before = rt.number_of_vertices() + rt.number_of_hidden_vertices();
    auto v = rt.insert(Regular::Weighted_point(Regular::Bare_point(g.position.x(), g.position.y()),
                                               g.radius * g.radius));
    if (rt.number_of_vertices() + rt.number_of_hidden_vertices() > before) {
      v->info() = static_cast<uint32_t>(i);
      handles[i] = v;
    }
  }
  std::vector<std::vector<uint32_t>> neighbours(d.generators.size());
  std::vector<char> visible(d.generators.size(), 0);
  for (auto v = rt.finite_vertices_begin(); v != rt.finite_vertices_end(); ++v)
    visible[v->info()] = 1;
  for (auto e = rt.finite_edges_begin(); e != rt.finite_edges_end(); ++e) {
    const uint32_t a = e->first->vertex(Regular::cw(e->second))->info();
    const uint32_t b = e->first->vertex(Regular::ccw(e->second))->info();
    neighbours[a].push_back(b);
    neighbours[b].push_back(a);
  }

  // Each visible generator's cell: the battlefield clipped by the half-plane of every neighbour,
  // in neighbour index order, so the polygon does not depend on CGAL's iteration order.
  // pow_i(x) <= pow_j(x)  <=>  2 (c_j - c_i).x <= |c_j|^2 - |c_i|^2 - r_j^2 + r_i^2.
  const double eps = 1e-12 * std::max(1.0, rect.diagonal());
  TaggedPolygon box{
      {rect.min, {rect.max.x(), rect.min.y()}, rect.max, {rect.min.x(), rect.max.y()}},
      {-1, -1, -1, -1}};
  d.cellOf.assign(d.generators.size(), -1);
  for (uint32_t i = 0; i < d.generators.size(); ++i) {
    if (!visible[i]) continue;
    std::vector<uint32_t>& ns = neighbours[i];
    std::sort(ns.begin(), ns.end());
    ns.erase(std::unique(ns.begin(), ns.end()), ns.end());
    const PowerGenerator& gi = d.generators[i];
    TaggedPolygon cell = box;
    for (uint32_t j : ns) {
      const PowerGenerator& gj = d.generators[j];
      const Vec2 n = 2.0 * (gj.position - gi.position);
      const double c = gj.position.squaredNorm() - gi.position.squaredNorm() -
                       gj.radius * gj.radius + gi.radius * gi.radius;
      cell = clip(cell, n, c, static_cast<int32_t>(j), eps);
      if (cell.v.empty()) break;
    }
    if (cell.v.empty()) continue;
    d.cellOf[i] = static_cast<int32_t>(d.cells.size());
    d.cells.push_back({i, std::move(cell.v), std::move(cell.across)});
  }
  return d;
}

int32_t PowerDiagram::locate(const Vec2& p) const {
  if (!battlefield.contains(p)) return -1;
  int32_t best = -1;
  double bestPower = std::numeric_limits<double>::infinity();
  for (const PowerCell& c : cells) {
    const double pw = generators[c.generator].power(p);
    if (pw < bestPower) {
      bestPower = pw;
      best = static_cast<int32_t>(&c - cells.data());
    }
  }
  return best;
}

}  // namespace uav::planner

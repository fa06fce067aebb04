// One of the two translation units of the planner's roadmap that include CGAL (with
// voronoi_updater.cpp): its headers cost tens of seconds to compile, so everything else sees the
// plain VoronoiRoadmap of the header.
#include "planner/roadmap/voronoi_dual.h"

namespace uav::planner {
namespace voronoi {
namespace {

/// Clips origin + t*dir, t in [t0, t1], to the battlefield; appends it when something is left.
void addClipped(const Rect& rect, const Vec2& origin, const Vec2& dir, double t0, double t1,
                uint32_t ga, uint32_t gb, std::vector<RawEdge>& out) {
  if (!clipToRect(rect, origin, dir, t0, t1)) return;
  // Rounding may leave a clip point a hair outside the border: put it back on it.
  auto inside = [&](const Vec2& p) {
    return Vec2(std::clamp(p.x(), rect.min.x(), rect.max.x()),
                std::clamp(p.y(), rect.min.y(), rect.max.y()));
  };
  out.push_back(
      {inside(origin + t0 * dir), inside(origin + t1 * dir), std::min(ga, gb), std::max(ga, gb)});
}

/// Circumcentre of a finite face, from its generators sorted by id.
Vec2 circumcentre(const ThreatField& field, Delaunay::Face_handle f) {
  uint32_t g[3] = {f->vertex(0)->info().generator, f->vertex(1)->info().generator,
                   f->vertex(2)->info().generator};
  std::sort(g, g + 3);
  const Vec2 a = field.generatorPosition(g[0]), b = field.generatorPosition(g[1]),
             c = field.generatorPosition(g[2]);
  const Vec2 ab = b - a, ac = c - a;
  const double d = 2.0 * (ab.x() * ac.y() - ab.y() * ac.x());
  const double ab2 = ab.squaredNorm(), ac2 = ac.squaredNorm();
  return a + Vec2((ac.y() * ab2 - ab.y() * ac2) / d, (ab.x() * ac2 - ac.x() * ab2) / d);
}

/// Beyond the field from the midpoint of generators ga and gb: where a flat face's vertex stands.
double farFromField(const ThreatField& field, uint32_t ga, uint32_t gb) {
  const Rect& rect = field.battlefield;
  const Vec2 mid = 0.5 * (field.generatorPosition(ga) + field.generatorPosition(gb));
  return rayLength(rect) + (mid - 0.5 * (rect.min + rect.max)).norm();
}

/// The Voronoi vertex of a finite face as seen from its edge (ga, gb): the circumcentre, or, for
/// a face so flat that the rounded circumcentre is not finite (its denominator underflows while
/// the exact predicates still see a triangle: a point 1e-320 km off the line of two others), a
/// point farFromField(...) km from the edge's midpoint along its bisector, on the side where the
/// exact circumcentre lies. That side follows from exact predicates: the circumcentre lies off the
/// face's longest edge p0p1, towards its third point p2 when p2 is outside the circle on p0p1 as
/// diameter, away from it when inside.
Vec2 voronoiVertex(const ThreatField& field, Delaunay::Face_handle f, uint32_t ga, uint32_t gb,
                   const std::vector<Vec2>* centres, bool* flat = nullptr) {
  const Vec2 centre = centres ? (*centres)[f->info()] : circumcentre(field, f);
  if (flat) *flat = !(std::isfinite(centre.x()) && std::isfinite(centre.y()));
  if (std::isfinite(centre.x()) && std::isfinite(centre.y())) return centre;
  uint32_t g[3] = {f->vertex(0)->info().generator, f->vertex(1)->info().generator,
                   f->vertex(2)->info().generator};
  std::sort(g, g + 3);
  auto site = [&](uint32_t i) { return field.generatorPosition(i); };
  auto point = [](const Vec2& v) { return Kernel::Point_2(v.x(), v.y()); };
  int longest = 0;  // the edge g[k] g[k + 1 mod 3] of largest length
  for (int k = 1; k < 3; ++k)
    if ((site(g[(k + 1) % 3]) - site(g[k])).squaredNorm() >
        (site(g[(longest + 1) % 3]) - site(g[longest])).squaredNorm())
      longest = k;
  const Vec2 p0 = site(g[longest]), p1 = site(g[(longest + 1) % 3]),
             p2 = site(g[(longest + 2) % 3]);
  const bool left = CGAL::orientation(point(p0), point(p1), point(p2)) == CGAL::LEFT_TURN;
  const bool inside =
      CGAL::side_of_bounded_circle(point(p0), point(p1), point(p2)) == CGAL::ON_BOUNDED_SIDE;
  const Vec2 longNormal = Vec2(-(p1 - p0).y(), (p1 - p0).x()).normalized();
  const double side = (left ? 1.0 : -1.0) * (inside ? -1.0 : 1.0);  // along longNormal
  const Vec2 ab = site(gb) - site(ga);
  Vec2 normal = Vec2(-ab.y(), ab.x()).normalized();
  if (side * normal.dot(longNormal) < 0.0) normal = -normal;
  return 0.5 * (site(ga) + site(gb)) + farFromField(field, ga, gb) * normal;
}

/// The whole bisector line of a and b, clipped, parameterised from the point of the line nearest
/// the field centre.
void addBisectorLine(const Rect& rect, const Vec2& a, const Vec2& b, double big, uint32_t ga,
                     uint32_t gb, std::vector<RawEdge>& out) {
  const Vec2 mid = 0.5 * (a + b);
  const Vec2 ab = b - a;
  const Vec2 dir = Vec2(-ab.y(), ab.x()).normalized();
  const Vec2 c = 0.5 * (rect.min + rect.max);
  addClipped(rect, mid + (c - mid).dot(dir) * dir, dir, -big, big, ga, gb, out);
}

/// Merges points closer than eps into one node. Sorting by x then sweeping makes the node ids
/// independent of CGAL's internal iteration order.
struct NodeMerger {
  double eps;
  std::vector<Vec2> points;

  std::vector<uint32_t> merge(std::vector<Vec2>& nodesOut) {
    // Sorted as (x, y, index) records, not as indices into `points`: the same order, without a
    // cache miss per comparison (a third of the roadmap's time at 100,000 threats before).
    struct Key {
      double x, y;
      uint32_t i;
    };
    std::vector<Key> keys(points.size());
    for (uint32_t i = 0; i < points.size(); ++i) keys[i] = {points[i].x(), points[i].y(), i};
    std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
      return std::tie(a.x, a.y, a.i) < std::tie(b.x, b.y, b.i);
    });
    std::vector<uint32_t> order(points.size());
    for (size_t k = 0; k < keys.size(); ++k) order[k] = keys[k].i;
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

Delaunay triangulate(const ThreatField& field) {
  const size_t n = field.threatCount();
  // A duplicate position keeps the lowest threat index: the distinct positions are found first
  // (sorted by position, then index), and inserted all at once, which lets CGAL sort them along
  // a Hilbert curve (one by one in the field's order, each insertion would walk from the last:
  // O(N^1.5), 2.7 s at 125,000 threats).
  struct Key {
    double x, y;
    uint32_t i;
  };
  std::vector<Key> keys(n);
  for (uint32_t i = 0; i < n; ++i) {
    const Vec2 p = field.threatPosition(i);
    keys[i] = {p.x(), p.y(), i};
  }
  std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
    return std::tie(a.x, a.y, a.i) < std::tie(b.x, b.y, b.i);
  });
  std::vector<uint32_t> order(n);
  for (size_t k = 0; k < n; ++k) order[k] = keys[k].i;
  std::vector<std::pair<Kernel::Point_2, VertexInfo>> distinct;
  distinct.reserve(n);
  for (size_t k = 0; k < n; ++k) {
    const Vec2 p = field.threatPosition(order[k]);
    if (k > 0 && p == field.threatPosition(order[k - 1])) continue;
    const uint32_t generator = field.generatorOf(order[k]);
    distinct.emplace_back(Kernel::Point_2(p.x(), p.y()), VertexInfo{generator, generator});
  }
  Delaunay dt;
  dt.insert(distinct.begin(), distinct.end());
  return dt;
}

void addDualOf(const ThreatField& field, const Delaunay& dt, Delaunay::Face_handle face, int i,
               std::vector<RawEdge>& out, const std::vector<Vec2>* centres) {
  // The duals are computed here from the generators themselves, each in a canonical order
  // (lower generator id, so lower threat index, first), rather than with CGAL's dual(): which face
  // CGAL reports an edge from, and in which vertex rotation, varies between runs, and the rounding
  // of a circumcentre or a clip point must not.
  const Rect& rect = field.battlefield;
  const double big = rayLength(rect);
  auto site = [&](uint32_t g) { return field.generatorPosition(g); };
  uint32_t ga = face->vertex(Delaunay::cw(i))->info().generator,
           gb = face->vertex(Delaunay::ccw(i))->info().generator;
  if (ga > gb) std::swap(ga, gb);
  const auto other = face->neighbor(i);
  const bool faceFinite = !dt.is_infinite(face), otherFinite = !dt.is_infinite(other);
  if (faceFinite && otherFinite) {
    Vec2 p = voronoiVertex(field, face, ga, gb, centres),
         q = voronoiVertex(field, other, ga, gb, centres);
    if (std::tie(q.x(), q.y()) < std::tie(p.x(), p.y())) std::swap(p, q);
    addClipped(rect, p, q - p, 0.0, 1.0, ga, gb, out);
  } else if (faceFinite || otherFinite) {
    // A ray from the finite face's circumcentre, along the bisector, away from that face's
    // third generator (the hull edge faces the infinite side).
    const auto finite = faceFinite ? face : other;
    bool flat = false;
    const Vec2 origin = voronoiVertex(field, finite, ga, gb, centres, &flat);
    uint32_t third = 0;
    for (int k = 0; k < 3; ++k) {
      const uint32_t g = finite->vertex(k)->info().generator;
      if (g != ga && g != gb) third = g;
    }
    const Vec2 ab = site(gb) - site(ga);
    Vec2 dir(-ab.y(), ab.x());
    if (dir.dot(0.5 * (site(ga) + site(gb)) - site(third)) < 0.0) dir = -dir;
    // From a flat face's far vertex the ray may come back across the whole field.
    addClipped(rect, origin, dir.normalized(), 0.0,
               flat ? big + 2.0 * farFromField(field, ga, gb) : big, ga, gb, out);
  }
}

VoronoiRoadmap roadmapOf(const ThreatField& field, const Delaunay& dt,
                         std::vector<RawEnds>* rawEnds) {
  VoronoiRoadmap map;
  const Rect& rect = field.battlefield;
  map.generatorCount = dt.number_of_vertices();
  if (dt.dimension() < 1) return map;  // 0 or 1 distinct generator: no bisector at all

  auto site = [&](uint32_t g) { return field.generatorPosition(g); };
  std::vector<RawEdge> raw;
  if (dt.dimension() == 1) {
    // All generators collinear: the bisectors of neighbours along the line, as full lines.
    std::vector<uint32_t> gens;
    for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v)
      gens.push_back(v->info().generator);
    std::sort(gens.begin(), gens.end());
    const Vec2 axis = (site(gens.back()) - site(gens.front())).normalized();
    std::sort(gens.begin(), gens.end(), [&](uint32_t x, uint32_t y) {
      return std::make_pair(site(x).dot(axis), x) < std::make_pair(site(y).dot(axis), y);
    });
    for (size_t i = 0; i + 1 < gens.size(); ++i) {
      const uint32_t ga = std::min(gens[i], gens[i + 1]), gb = std::max(gens[i], gens[i + 1]);
      addBisectorLine(rect, site(ga), site(gb), rayLength(rect), ga, gb, raw);
    }
  } else {
    // Each finite face's circumcentre once, in the faces' order (the triangulation is not
    // changed here, so the face infos are this table's alone).
    std::vector<Vec2> centres;
    centres.reserve(dt.number_of_faces());
    for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
      f->info() = static_cast<uint32_t>(centres.size());
      centres.push_back(circumcentre(field, f));
    }
    raw.reserve(dt.number_of_vertices() * 3);
    for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e)
      addDualOf(field, dt, e->first, e->second, raw, &centres);
  }

  // Merge endpoints: cocircular threats give Voronoi vertices that coincide up to rounding.
  NodeMerger merger{mergeDistance(rect), {}};
  for (const RawEdge& r : raw) {
    merger.points.push_back(r.p);
    merger.points.push_back(r.q);
  }
  const std::vector<uint32_t> nodeOf = merger.merge(map.nodes);

  // One edge per pair of end nodes, the first raw edge of each pair (a second is a duplicate
  // from cocircular generators), in the canonical order by (a, b): independent of CGAL's
  // iteration order. Sorting the (a, b, raw index) triples gives both at once.
  struct Candidate {
    uint32_t a, b, k;
  };
  std::vector<Candidate> candidates;
  candidates.reserve(raw.size());
  for (uint32_t k = 0; k < raw.size(); ++k) {
    const uint32_t a = nodeOf[2 * k], b = nodeOf[2 * k + 1];
    if (a == b) continue;  // zero-length: cocircular generators, or clipped to a corner point
    candidates.push_back({std::min(a, b), std::max(a, b), k});
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
    return std::tie(x.a, x.b, x.k) < std::tie(y.a, y.b, y.k);
  });
  map.edges.reserve(candidates.size());
  for (size_t c = 0; c < candidates.size(); ++c) {
    const Candidate& e = candidates[c];
    if (c > 0 && candidates[c - 1].a == e.a && candidates[c - 1].b == e.b) continue;
    map.edges.push_back({e.a, e.b, raw[e.k].genA, raw[e.k].genB});
    if (rawEnds) {
      const bool flipped = nodeOf[2 * e.k] > nodeOf[2 * e.k + 1];
      rawEnds->push_back(flipped ? RawEnds{raw[e.k].q, raw[e.k].p}
                                 : RawEnds{raw[e.k].p, raw[e.k].q});
    }
  }
  return map;
}

}  // namespace voronoi

VoronoiRoadmap VoronoiRoadmap::build(const ThreatField& field) {
  return voronoi::roadmapOf(field, voronoi::triangulate(field));
}

}  // namespace uav::planner

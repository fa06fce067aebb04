#pragma once
// Internal to the two CGAL translation units of the roadmap (voronoi_roadmap.cpp builds it,
// voronoi_updater.cpp changes it in place): the triangulation's types and the dual of one
// Delaunay edge, computed the same way by both so that an updated roadmap equals a rebuilt one.
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <array>
#include <numeric>
#include <tuple>
#include <vector>

#include "planner/roadmap/voronoi_roadmap.h"

namespace uav::planner::voronoi {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
/// What a Delaunay vertex carries: the generator id (ThreatField::generatorOf) of the threat it
/// stands for (the lowest of the threats at its position), and a serial number that never
/// changes while the vertex lives (the key of its Voronoi edges while generator ids move).
struct VertexInfo {
  uint32_t generator = 0;
  uint32_t serial = 0;
};
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, Kernel>;
/// A face carries its place in the build's table of circumcentres (roadmapOf), so that each is
/// computed once rather than once from each of its three edges.
using FaceBase = CGAL::Triangulation_face_base_with_info_2<uint32_t, Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, Tds>;

/// A clipped Voronoi piece before node merging.
struct RawEdge {
  Vec2 p, q;
  uint32_t genA, genB;
};

/// The triangulation of the field's distinct threat positions, each kept by its lowest index.
Delaunay triangulate(const ThreatField& field);
/// The end points of an edge as computed, before merging into nodes ({at a, at b}).
using RawEnds = std::array<Vec2, 2>;
/// The roadmap of a triangulation (canonical node and edge ids); with rawEnds, also each edge's
/// end points before merging (a node is the least, by x then y, of those merged into it).
VoronoiRoadmap roadmapOf(const ThreatField& field, const Delaunay& dt,
                         std::vector<RawEnds>* rawEnds = nullptr);
/// Far enough to stand for a ray's infinite end: beyond every point of the battlefield.
inline double rayLength(const Rect& rect) {
  return 4.0 * rect.diagonal() + 1.0;
}
/// Node merging distance: cocircular threats give Voronoi vertices equal up to rounding.
inline double mergeDistance(const Rect& rect) {
  return rect.tolerance();
}
/// Appends the clipped dual of the finite Delaunay edge (face, i) of a 2-D triangulation. With
/// `centres`, the finite faces' circumcentres by their info (roadmapOf's table), read, not
/// computed: the same points to the bit.
void addDualOf(const ThreatField& field, const Delaunay& dt, Delaunay::Face_handle face, int i,
               std::vector<RawEdge>& out, const std::vector<Vec2>* centres = nullptr);

}  // namespace uav::planner::voronoi

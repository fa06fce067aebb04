#pragma once
/// The Voronoi roadmap of a threat field: the corridors between neighbouring threats, clipped to
/// the battlefield, as an undirected graph. CGAL stays behind this header (voronoi_roadmap.cpp).
#include <cstdint>
#include <vector>

#include "planner/geometry.h"
#include "planner/threat_field.h"

namespace uav::planner {

/// One Voronoi edge: a segment of the bisector of two threats (its generators).
struct RoadmapEdge {
  uint32_t a = 0;           ///< node index of one end
  uint32_t b = 0;           ///< node index of the other end
  uint32_t generatorA = 0;  ///< generator id of one threat (ThreatField::generatorOf)
  uint32_t generatorB = 0;  ///< generator id of the other, the greater
};

/// Nodes are Voronoi vertices and the points where rays and lines meet the battlefield border.
/// Edge ids and node ids are stable for a given threat field, so plans are deterministic.
struct VoronoiRoadmap {
  std::vector<Vec2> nodes;         ///< km
  std::vector<RoadmapEdge> edges;  ///< undirected; no zero-length edges, no duplicates
  /// Generators that CGAL kept: duplicate threat positions collapse onto the first one.
  size_t generatorCount = 0;

  /// Builds the roadmap from the Delaunay dual of all threats (radars and SAM sites).
  /// Handles 0, 1 and 2 threats, all-collinear threats and duplicates (fewer or no edges).
  static VoronoiRoadmap build(const ThreatField& field);

  Vec2 edgeStart(const RoadmapEdge& e) const { return nodes[e.a]; }
  Vec2 edgeEnd(const RoadmapEdge& e) const { return nodes[e.b]; }
};

}  // namespace uav::planner

#pragma once
/// The battlefield's border as roadmap edges (roadmap_border.cpp).
#include "planner/geometry.h"
#include "planner/roadmap/voronoi_roadmap.h"

namespace uav::planner {

/// `map` completed by the battlefield's border where cells meet it: the four corners become
/// nodes, and the border between consecutive border nodes becomes edges (generators
/// UINT32_MAX), after the Voronoi edges. Node and edge ids of `map` are kept.
VoronoiRoadmap withBorder(const VoronoiRoadmap& map, const Rect& battlefield);

}  // namespace uav::planner

#pragma once
/// The floor of any Voronoi method: CGAL's Delaunay triangulation of a field's threats (the
/// roadmap's generators), timed in the same run as the phases that bench_scale measures, so
/// that each phase can be stated as "x times the triangulation" (docs/performance.md).
#include "planner/threat_field.h"

namespace uav::bench {

/// Builds the triangulation of every radar and SAM site of `field` once (CGAL's
/// Delaunay_triangulation_2 over the exact-predicates inexact-constructions kernel, points
/// inserted as a range: spatially sorted), and returns its number of vertices.
size_t triangulate(const planner::ThreatField& field);

/// Median wall time of triangulate(field) over a few builds, ms; measured once per field and
/// kept (bench_scale divides each phase by it).
double triangulationMs(const planner::ThreatField& field);

}  // namespace uav::bench

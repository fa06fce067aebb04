// CGAL's Delaunay triangulation of a field's threats, the floor bench_scale states its phases
// against. Its own translation unit: the only CGAL one of the benchmarks.
#include "delaunay_floor.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <vector>

namespace uav::bench {
namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangulation = CGAL::Delaunay_triangulation_2<Kernel>;
}  // namespace

size_t triangulate(const planner::ThreatField& field) {
  std::vector<Kernel::Point_2> points;
  points.reserve(field.threatCount());
  for (size_t i = 0; i < field.threatCount(); ++i) {
    const planner::Vec2 p = field.threatPosition(i);
    points.emplace_back(p.x(), p.y());
  }
  Triangulation t;
  t.insert(points.begin(), points.end());
  return t.number_of_vertices();
}

double triangulationMs(const planner::ThreatField& field) {
  static std::map<const planner::ThreatField*, double> measured;
  auto it = measured.find(&field);
  if (it != measured.end()) return it->second;
  std::vector<double> ms;
  for (int i = 0; i < 7; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    volatile size_t vertices = triangulate(field);
    (void)vertices;
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::nth_element(ms.begin(), ms.begin() + 3, ms.end());
  return measured[&field] = ms[3];
}

}  // namespace uav::bench

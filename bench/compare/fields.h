#pragma once
/// The problems of the comparison: the paper scenario's three targets and seeded random fields.
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "planner/field_generators.h"
#include "planner/planner.h"
#include "planner/threat_field.h"

namespace uav::compare {

struct Problem {
  std::string name;
  planner::ThreatField field;
  planner::PlannerParams params;  ///< for the uavsim planner (k among them)
  planner::Vec2 start, goal;
};

/// A random field in the image of the paper scenario: `radars` radars (kill radius 60-140 km,
/// gain 1e10 km^4) and `sams` SAM sites (dh 6 km, K = 1000, range 180 km) uniformly in the
/// middle 90% of a size x size field, with start (0.05, 0.05) x size and goal (0.95, 0.95) x size.
/// Threats whose kill zone (radar) or position (SAM) would come within 50 km of the start or
/// goal are drawn again. Deterministic for a seed (positions from raw mt19937_64 draws).
inline Problem randomProblem(uint64_t seed, int radars, int sams, double size = 4000.0) {
  std::mt19937_64 rng(seed);
  auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(rng() >> 11) / 9007199254740992.0);
  };
  Problem p;
  p.name = "random" + std::to_string(seed);
  p.field.battlefield = planner::Rect{{0.0, 0.0}, {size, size}};
  p.start = {0.05 * size, 0.05 * size};
  p.goal = {0.95 * size, 0.95 * size};
  auto clear = [&](const planner::Vec2& c, double r) {
    return (c - p.start).norm() > r + 50.0 && (c - p.goal).norm() > r + 50.0;
  };
  const double scale = size / 4000.0;
  while (static_cast<int>(p.field.radars.size()) < radars) {
    planner::Radar r;
    r.id = "R" + std::to_string(p.field.radars.size() + 1);
    r.position = {uniform(0.05 * size, 0.95 * size), uniform(0.05 * size, 0.95 * size)};
    r.killRadius = uniform(60.0, 140.0) * scale;
    r.gain = 1.0e10 * scale * scale * scale * scale;
    if (clear(r.position, r.killRadius)) p.field.radars.push_back(r);
  }
  while (static_cast<int>(p.field.sams.size()) < sams) {
    planner::SamSite s;
    s.id = "S" + std::to_string(p.field.sams.size() + 1);
    s.position = {uniform(0.05 * size, 0.95 * size), uniform(0.05 * size, 0.95 * size)};
    s.relativeHeight = 6.0;
    s.gain = 1000.0;
    s.range = 180.0 * scale;
    if (clear(s.position, 0.0)) p.field.sams.push_back(s);
  }
  p.params.k = 0.5;
  return p;
}

/// A problem on a density field (planner::scaleField, uniform: the scale fields of bench_scale,
/// from 10 to 1,000 radars here), from (200, 200) to (3800, 3800).
inline Problem densityProblem(uint64_t seed, int radars) {
  Problem p;
  p.name = "field" + std::to_string(radars);
  p.field = planner::scaleField(seed, radars);
  p.start = {200.0, 200.0};
  p.goal = {3800.0, 3800.0};
  p.params.k = 0.5;
  return p;
}

/// The 20 radar counts of the density fields, 10 to 1000 evenly on a log scale.
inline std::vector<int> densityCounts() {
  std::vector<int> n;
  for (int i = 0; i < 20; ++i)
    n.push_back(static_cast<int>(std::lround(10.0 * std::pow(100.0, i / 19.0))));
  return n;
}

}  // namespace uav::compare

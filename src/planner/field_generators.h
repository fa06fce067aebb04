#pragma once
/// Seeded random threat fields, the same on every machine (raw mt19937_64 draws, no
/// <random> distributions, whose output the standard leaves to the library): the density fields
/// of docs/comparison.md and the scale fields of docs/performance.md (bench_compare,
/// bench_planner, bench_scale and the threat-sum tests).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "planner/threat_field.h"

namespace uav::planner {

enum class FieldLayout { Uniform, Clustered };

/// A 4000 km square with `radars` radars at the density of 1,000 radars: kill radius 0.6 to 1.4
/// times 40 sqrt(1000 / N) km (the discs cover about a third of the field whatever N), gain
/// 1e10 (r0 / 120 km)^4 (the paper's at 120 km, so the cost at a kill circle is alike), and
/// N / 4 SAM sites (dh 6 km, K 1000, range 1.8 x the mean kill radius). Uniform: threats in the
/// middle 90 % of the field. Clustered: the same threats around N / 250 + 1 centres, bells of
/// spread 4 x the mean radius, wide voids between them. Threats whose kill zone (radar) or
/// position (SAM) would come within 50 km of (200, 200) or (3800, 3800) are drawn again.
/// The uniform field is docs/comparison.md's `fieldN` (bench/compare/fields.h, densityProblem).
inline ThreatField scaleField(uint64_t seed, int radars,
                              FieldLayout layout = FieldLayout::Uniform) {
  std::mt19937_64 rng(seed);
  auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(rng() >> 11) / 9007199254740992.0);
  };
  const double size = 4000.0, mean = 40.0 * std::sqrt(1000.0 / std::max(radars, 1));
  std::vector<Vec2> centres;
  if (layout == FieldLayout::Clustered) {
    for (int c = 0; c < radars / 250 + 1; ++c)
      centres.emplace_back(uniform(0.1 * size, 0.9 * size), uniform(0.1 * size, 0.9 * size));
  }
  auto position = [&]() -> Vec2 {
    if (layout == FieldLayout::Uniform)
      return {uniform(0.05 * size, 0.95 * size), uniform(0.05 * size, 0.95 * size)};
    // Sum of three uniforms: a bell of spread 4 x mean around a centre, cheap and portable.
    const Vec2 c = centres[rng() % centres.size()];
    auto bell = [&] { return uniform(0, 1) + uniform(0, 1) + uniform(0, 1) - 1.5; };
    const double s = 4.0 * mean;
    const double dx = bell(), dy = bell();
    return (c + s * Vec2(dx, dy)).cwiseMax(Vec2(0.0, 0.0)).cwiseMin(Vec2(size, size));
  };
  const Vec2 start(200.0, 200.0), goal(3800.0, 3800.0);
  auto clear = [&](const Vec2& p, double r) {
    return (p - start).norm() > r + 50.0 && (p - goal).norm() > r + 50.0;
  };
  ThreatField f;
  f.battlefield = Rect{{0.0, 0.0}, {size, size}};
  f.radars.reserve(radars);
  while (static_cast<int>(f.radars.size()) < radars) {
    Radar r;
    r.position = position();
    r.killRadius = mean * uniform(0.6, 1.4);
    r.gain = 1.0e10 * std::pow(r.killRadius / 120.0, 4);
    if (!clear(r.position, r.killRadius)) continue;
    r.id = "R" + std::to_string(f.radars.size() + 1);
    f.radars.push_back(std::move(r));
  }
  while (static_cast<int>(f.sams.size()) < radars / 4) {
    SamSite s;
    s.position = position();
    s.relativeHeight = 6.0;
    s.gain = 1000.0;
    s.range = 1.8 * mean;
    if (!clear(s.position, 0.0)) continue;
    s.id = "S" + std::to_string(f.sams.size() + 1);
    f.sams.push_back(std::move(s));
  }
  return f;
}

}  // namespace uav::planner

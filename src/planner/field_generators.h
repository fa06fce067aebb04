#pragma once
/// Seeded random threat fields, the same on every machine (raw mt19937_64 draws, no
/// <random> distributions, whose output the standard leaves to the library): the scale fields
/// of docs/performance.md, used by bench_scale and the threat-sum tests.
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "planner/threat_field.h"

namespace uav::planner {

enum class FieldLayout { Uniform, Clustered };

/// A 4000 km square with `radars` radars at the density of 1,000 radars (kill radius
/// 40 sqrt(1000 / N) km, scattered by 0.6-1.4; gain 1e10 (r0 / 120 km)^4) and N / 4 SAM sites
/// (dh 6 km, K 1000, range 1.8 x the mean kill radius). Clustered: the same threats around
/// N / 250 + 1 centres, Gaussian-like with a 4 x mean-radius spread, wide voids between them.
/// Kill zones may overlap; nothing is placed within 50 km of (200, 200) or (3800, 3800).
inline ThreatField scaleField(uint64_t seed, int radars, FieldLayout layout = FieldLayout::Uniform) {
  std::mt19937_64 rng(seed);
  auto unit = [&] { return static_cast<double>(rng() >> 11) / 9007199254740992.0; };
  const double size = 4000.0, mean = 40.0 * std::sqrt(1000.0 / std::max(radars, 1));
  std::vector<Vec2> centres;
  const int clusters = radars / 250 + 1;
  for (int c = 0; c < clusters; ++c) centres.emplace_back(size * (0.1 + 0.8 * unit()), size * (0.1 + 0.8 * unit()));
  auto position = [&]() -> Vec2 {
    if (layout == FieldLayout::Uniform) return {size * (0.02 + 0.96 * unit()), size * (0.02 + 0.96 * unit())};
    // Sum of three uniforms: a bell of spread 4 x mean around a centre, cheap and portable.
    const Vec2 c = centres[rng() % centres.size()];
    const double s = 4.0 * mean;
    const Vec2 p = c + s * Vec2(unit() + unit() + unit() - 1.5, unit() + unit() + unit() - 1.5);
    return p.cwiseMax(Vec2(0.0, 0.0)).cwiseMin(Vec2(size, size));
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
    r.killRadius = mean * (0.6 + 0.8 * unit());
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

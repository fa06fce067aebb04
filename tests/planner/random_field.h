#pragma once
// Seeded random threat fields for property tests: same seed, same field.
#include <algorithm>
#include <random>

#include "planner/threat_field.h"

namespace uav::planner::testing {

/// `radars` radars and `sams` SAM sites uniformly in [0, size]^2, with kill radii in
/// [rMin, rMax]. Deterministic for a seed (std::mt19937_64 is specified by the standard; the
/// distributions are not, so positions are built from raw draws).
inline ThreatField randomField(uint64_t seed, int radars, int sams, double size = 1000.0,
                               double rMin = 20.0, double rMax = 60.0) {
  std::mt19937_64 rng(seed);
  auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(rng() >> 11) / 9007199254740992.0);
  };
  ThreatField f;
  f.battlefield = Rect{{0.0, 0.0}, {size, size}};
  for (int i = 0; i < radars; ++i) {
    Radar r;
    r.id = "R" + std::to_string(i);
    r.position = {uniform(0.05 * size, 0.95 * size), uniform(0.05 * size, 0.95 * size)};
    r.killRadius = uniform(rMin, rMax);
    r.gain = 1.0e9;
    f.radars.push_back(r);
  }
  for (int i = 0; i < sams; ++i) {
    SamSite s;
    s.id = "S" + std::to_string(i);
    s.position = {uniform(0.05 * size, 0.95 * size), uniform(0.05 * size, 0.95 * size)};
    s.relativeHeight = 5.0;
    s.gain = 100.0;
    s.range = 100.0;
    f.sams.push_back(s);
  }
  return f;
}

/// A uniformly random point of the battlefield outside every kill zone.
inline Vec2 randomFreePoint(const ThreatField& f, std::mt19937_64& rng) {
  for (;;) {
    const Vec2 p(
        f.battlefield.min.x() + f.battlefield.width() * ((rng() >> 11) / 9007199254740992.0),
        f.battlefield.min.y() + f.battlefield.height() * ((rng() >> 11) / 9007199254740992.0));
    if (f.radarMargin(p) > 0.0) return p;
  }
}

}  // namespace uav::planner::testing

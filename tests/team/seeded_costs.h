#pragma once
// Seeded allocation instances and the exhaustive oracle, shared by the team's tests and
// bench_team.
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "team/allocation.h"

namespace uav::team::test {

/// UAVs and targets at seeded points of a square of `squareKm`, leg costs the distances times a
/// pace of 0.5-1.5 per UAV (the times of UAVs of different speeds), and with `holes` some legs
/// impossible (a target a UAV cannot reach, a pair of targets no path joins).
inline LegCosts seededCosts(uint32_t seed, size_t uavs, size_t targets, double squareKm,
                            bool holes) {
  std::mt19937 rng(seed);
  auto unit = [&] { return rng() / 4294967296.0; };
  std::vector<double> tx(targets), ty(targets);
  for (size_t t = 0; t < targets; ++t) tx[t] = squareKm * unit(), ty[t] = squareKm * unit();
  LegCosts c(uavs, targets);
  for (size_t u = 0; u < uavs; ++u) {
    const double ux = squareKm * unit(), uy = squareKm * unit(), pace = 0.5 + unit();
    for (size_t to = 0; to < targets; ++to) {
      const bool blocked = holes && unit() < 0.15;
      c.setLeg(u, LegCosts::kStart, to,
               blocked ? INFINITY : pace * std::hypot(tx[to] - ux, ty[to] - uy));
      for (size_t from = 0; from < targets; ++from) {
        if (from == to) continue;
        const bool cut = holes && unit() < 0.1;
        c.setLeg(u, from, to,
                 cut ? INFINITY : pace * std::hypot(tx[to] - tx[from], ty[to] - ty[from]));
      }
    }
  }
  return c;
}

/// The least objective over every way to give each target to a UAV at a place in its route
/// (every target served): the oracle of the exact method.
inline double bestByEnumeration(const LegCosts& c, Objective o) {
  double best = INFINITY;
  std::vector<std::vector<size_t>> routes(c.uavs());
  auto search = [&](auto&& self, size_t t) -> void {
    if (t == c.targets()) {
      best = std::min(best, evaluate(c, o, routes));
      return;
    }
    for (auto& r : routes)
      for (size_t at = 0; at <= r.size(); ++at) {
        r.insert(r.begin() + static_cast<std::ptrdiff_t>(at), t);
        self(self, t + 1);
        r.erase(r.begin() + static_cast<std::ptrdiff_t>(at));
      }
  };
  search(search, 0);
  return best;
}

}  // namespace uav::team::test

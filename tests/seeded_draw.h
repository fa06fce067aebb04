#pragma once
// Seeded draws for the random property tests (random_world_test, random_team_test): the same
// seed gives the same numbers on every machine (mt19937_64 and our own scaling, not the
// library's distributions, whose results differ between implementations).
#include <cstdint>
#include <random>

namespace uav::seeded {

class Draw {
 public:
  explicit Draw(uint64_t seed) : rng_(seed) {}
  /// In [lo, hi).
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(rng_() >> 11) / 9007199254740992.0);
  }
  /// In [0, n).
  int below(int n) { return static_cast<int>(rng_() % static_cast<uint64_t>(n)); }

 private:
  std::mt19937_64 rng_;
};

}  // namespace uav::seeded

#pragma once
/// Random numbers that are the same on every machine and compiler. The standard library's
/// distributions (uniform_real_distribution, normal_distribution) are implementation-defined,
/// so generated scenario families would differ between libstdc++ and libc++; these do not.
#include <cmath>
#include <cstdint>
#include <numbers>

namespace uav::campaign {

/// SplitMix64 (Steele, Lea and Flood 2014): one 64-bit state, full period, good mixing; also
/// used to derive independent per-scenario seeds from (family seed, index).
class PortableRandom {
 public:
  explicit PortableRandom(uint64_t seed) : state_(seed) {}

  uint64_t next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1), from the top 53 bits: exact in a double.
  double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  /// Uniform integer in [lo, hi] (hi - lo small: the modulo bias is below 1e-15).
  int integer(int lo, int hi) {
    return lo + static_cast<int>(next() % static_cast<uint64_t>(hi - lo + 1));
  }
  /// Standard normal by Box-Muller (the sine branch is discarded). libm's log and cos may
  /// differ in the last bit between C libraries; generated positions are rounded to metres,
  /// so that can show only at a rounding boundary.
  double normal() {
    const double u1 = 1.0 - unit();  // (0, 1]: log is finite
    const double u2 = unit();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  uint64_t state_;
};

/// The seed of scenario `index` of a family with `seed`: independent streams per index, so
/// scenario 7 is the same whether 10 or 10,000 are generated.
inline uint64_t scenarioSeed(uint64_t familySeed, uint64_t index) {
  PortableRandom r(familySeed ^ (0xD1B54A32D192ED03ull * (index + 1)));
  return r.next();
}

}  // namespace uav::campaign

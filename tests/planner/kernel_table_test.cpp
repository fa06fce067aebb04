// The tabulated short-range kernels: each table within the error it states, its two-lane form
// and the kernels' array forms equal to the one-at-a-time values to the last bit, and the
// three-point queries of the split sums equal to three single queries to the last bit (so that
// batching an edge's sample points changes no cost).
#include "planner/cost/kernel_table.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "planner/cost/split_sum.h"
#include "planner/cost/threat_sums.h"
#include "planner/field_generators.h"

namespace uav::planner {
namespace {

/// Largest |table - f| on a fine sweep of [0, end), and beyond the end (where the table is 0).
template <class F>
double worstError(const CubicTable& table, F f) {
  double worst = 0.0;
  for (double x = 0.0; x < table.end(); x += 1.0 / 4096.0 + 1e-9)
    worst = std::max(worst, std::abs(table(x) - f(x)));
  return worst;
}

TEST(CubicTable, TheRadarDecayIsWithinItsStatedBound) {
  const auto f = [](double u) { return std::exp(-u) * (1.0 + u); };
  const CubicTable table(
      f, [](double u) { return -u * std::exp(-u); }, 45.0, 32);
  // (1/32)^4 / 384 * max|f''''|, f'''' = (u - 3) e^{-u}: at most 3.
  EXPECT_LE(worstError(table, f), 3.0 / (384.0 * std::pow(32.0, 4)));
  EXPECT_GT(worstError(table, f), 0.0);  // a table, not the function itself
  EXPECT_EQ(table(46.0), 0.0);
  EXPECT_EQ(table(std::nan("")), 0.0);
}

TEST(CubicTable, TheSamDecayIsWithinItsStatedBound) {
  const auto f = [](double x) { return std::erfc(x); };
  const CubicTable table(
      f, [](double x) { return -2.0 / std::sqrt(std::numbers::pi) * std::exp(-x * x); }, 6.5, 64);
  // erfc^(4)(x) = (2 / sqrt(pi)) (8 x^3 - 12 x) e^{-x^2}: at most 4.405 (at x = 0.46).
  EXPECT_LE(worstError(table, f), 4.405 / (384.0 * std::pow(64.0, 4)));
  EXPECT_EQ(table(7.0), 0.0);
}

TEST(CubicTable, ACoarseTableMissesItsBound) {
  // The bound is not vacuous: four steps per unit are far outside the 32-step bound.
  const auto f = [](double u) { return std::exp(-u) * (1.0 + u); };
  const CubicTable table(
      f, [](double u) { return -u * std::exp(-u); }, 45.0, 4);
  EXPECT_GT(worstError(table, f), 3.0 / (384.0 * std::pow(32.0, 4)));
}

/// The same double, bit for bit (also for NaN and the signs of zeros and infinities).
bool sameBits(double x, double y) {
  return std::bit_cast<uint64_t>(x) == std::bit_cast<uint64_t>(y);
}

#ifdef __SSE2__
TEST(CubicTable, TwoLanesAtOnceEqualOneAtATimeBitForBit) {
  const CubicTable table([](double u) { return std::exp(-u) * (1.0 + u); },
                         [](double u) { return -u * std::exp(-u); }, 45.0, 32);
  std::vector<double> x = {0.0,         1e-300,      1.0 / 32.0,
                           44.99999999, table.end(), 45.5,
                           1e300,       -0.0,        std::numeric_limits<double>::infinity(),
                           std::nan("")};
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> any(0.0, 50.0);
  for (int i = 0; i < 20000; ++i) x.push_back(any(rng));
  for (size_t k = 0; k + 1 < x.size(); ++k) {
    alignas(16) double out[2];
    _mm_storeu_pd(out, table(_mm_set_pd(x[k + 1], x[k])));
    ASSERT_TRUE(sameBits(out[0], table(x[k]))) << x[k];
    ASSERT_TRUE(sameBits(out[1], table(x[k + 1]))) << x[k + 1];
  }
}
#endif

TEST(SplitKernels, NearTermsTwoAtATimeEqualNearTermBitForBit) {
  InverseFourthKernel radar;
  radar.a = 35.7;
  InverseSlantKernel sam;
  sam.b = 17.9;
  sam.height = 2.5;
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> reach(0.0, 1.0);
  for (size_t n : {size_t{0}, size_t{1}, size_t{2}, size_t{7}, size_t{128}}) {
    for (int round = 0; round < 50; ++round) {
      std::vector<double> d2(n), radarOut(n), samOut(n);
      for (double& d : d2) {
        const double c = 3.0 * radar.cutoff(1e-7);  // within, at and far beyond the cutoff
        d = c * c * reach(rng);
      }
      if (n >= 2) {
        d2[0] = 0.0;  // on a threat: +infinity for the radar term
        d2[1] = std::numeric_limits<double>::infinity();  // a removed threat: 0
      }
      radar.nearTerms(d2.data(), radarOut.data(), n);
      sam.nearTerms(d2.data(), samOut.data(), n);
      for (size_t k = 0; k < n; ++k) {
        ASSERT_TRUE(sameBits(radarOut[k], radar.nearTerm(d2[k]))) << n << " " << k << " " << d2[k];
        ASSERT_TRUE(sameBits(samOut[k], sam.nearTerm(d2[k]))) << n << " " << k << " " << d2[k];
      }
    }
  }
}

TEST(ThreatSums, ThreeSamplePointsAtOnceEqualThreeSingleQueriesBitForBit) {
  ThreatSumOptions split;
  split.exactUpTo = 0;
  for (FieldLayout layout : {FieldLayout::Uniform, FieldLayout::Clustered}) {
    const ThreatField field = scaleField(3, 3000, layout);
    ThreatSums sums(field, split);
    // Changes after construction take the same path in both.
    Radar popUp = field.radars.front();
    popUp.position += Vec2(35.0, -20.0);
    sums.add(popUp);
    sums.remove(field.radars.back());
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> at(-100.0, 4100.0), step(-60.0, 60.0);
    for (int i = 0; i < 3000; ++i) {
      // Mostly edges of a spacing or so; every tenth one long, whose windows do not overlap.
      const double scale = i % 10 == 0 ? 20.0 : 1.0;
      const Vec2 a(at(rng), at(rng)), b = a + scale * Vec2(step(rng), step(rng));
      const std::array<Vec2, 3> q = {a + (b - a) / 6.0, 0.5 * (a + b), a + 5.0 * (b - a) / 6.0};
      std::array<double, 3> radar{}, sam{};
      sums.samples(q, radar, sam);
      for (int k = 0; k < 3; ++k) {
        ASSERT_EQ(radar[k], sums.radar(q[k])) << i << " " << k;
        ASSERT_EQ(sam[k], sums.sam(q[k])) << i << " " << k;
      }
    }
  }
}

}  // namespace
}  // namespace uav::planner

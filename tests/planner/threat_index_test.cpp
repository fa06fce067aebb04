#include "planner/threat_index.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "planner/methods/paper/apf.h"
#include "random_field.h"

namespace uav::planner {
namespace {

TEST(ThreatIndex, LethalEqualsThePlainMarginOnRandomSegments) {
  for (int threats : {5, 40, 400}) {  // below and above the grid threshold
    const ThreatField f = testing::randomField(threats, threats, threats / 4, 4000.0, 10.0, 80.0);
    const ThreatIndex index(f, 150.0);
    std::mt19937_64 rng(threats);
    auto u = [&](double lo, double hi) {
      return lo + (hi - lo) * (double(rng() >> 11) / 9007199254740992.0);
    };
    int lethal = 0;
    for (int i = 0; i < 20000; ++i) {
      const Vec2 a{u(-200, 4200), u(-200, 4200)};
      const double len = i % 10 == 0 ? u(0, 2000) : u(0, 3);  // mostly APF steps, some long pieces
      const double h = u(-std::numbers::pi, std::numbers::pi);
      const Vec2 b = a + len * Vec2(std::cos(h), std::sin(h));
      const bool expected = f.radarMargin(a, b) <= 0.0;
      ASSERT_EQ(index.lethal(a, b), expected) << threats << " threats, segment " << i;
      lethal += expected ? 1 : 0;
    }
    EXPECT_GT(lethal, 20) << "the property was exercised";
  }
}

TEST(ThreatIndex, RadarMarginIsThePlainMarginBitForBit) {
  // Dense and sparse fields, segments near and far (beyond the reach the index falls back to
  // every radar), short flight steps and long pieces; after changes in place as well.
  for (int threats : {5, 40, 400, 4000}) {
    ThreatField f = testing::randomField(threats, threats, threats / 4, 4000.0, 10.0, 80.0);
    ThreatIndex index(f, 150.0);
    std::mt19937_64 rng(threats + 1);
    auto u = [&](double lo, double hi) {
      return lo + (hi - lo) * (double(rng() >> 11) / 9007199254740992.0);
    };
    for (int round = 0; round < 2; ++round) {
      for (int i = 0; i < 5000; ++i) {
        const Vec2 a{u(-3000, 7000), u(-3000, 7000)};
        const double len = i % 10 == 0 ? u(0, 2000) : u(0, 3);
        const double h = u(-std::numbers::pi, std::numbers::pi);
        const Vec2 b = a + len * Vec2(std::cos(h), std::sin(h));
        ASSERT_EQ(index.radarMargin(a, b), f.radarMargin(a, b)) << threats << ", segment " << i;
      }
      // Changes as the planner makes them: one radar appended, one removed (the last moves).
      Radar r;
      r.position = {u(0, 4000), u(0, 4000)};
      r.killRadius = 50.0;
      f.radars.push_back(r);
      index.addRadar(r);
      f.radars[1] = f.radars.back();
      f.radars.pop_back();
      index.removeRadar(1);
    }
  }
}

TEST(ThreatIndex, ApfForceEqualsThePlainSumBitForBit) {
  const ThreatField f = testing::randomField(9, 300, 60, 4000.0, 10.0, 60.0);
  ApfParams p;
  const ThreatIndex index(f, p.rho0);
  std::mt19937_64 rng(3);
  auto u = [&](double lo, double hi) {
    return lo + (hi - lo) * (double(rng() >> 11) / 9007199254740992.0);
  };
  for (int i = 0; i < 5000; ++i) {
    const Vec2 q{u(0, 4000), u(0, 4000)}, goal{u(0, 4000), u(0, 4000)};
    // The plain sum over every threat, in index order, as equations (6)-(9) read.
    Vec2 plain = p.xi * (goal - q);
    const double rhoG = (goal - q).norm();
    const Vec2 toGoal = (goal - q) / rhoG;
    auto add = [&](const Vec2& c, double edge) {
      const Vec2 away = q - c;
      const double rho = std::max(away.norm() - edge, 1e-6);
      if (rho > p.rho0 || away.norm() <= 0.0) return;
      const double inv = 1.0 / rho - 1.0 / p.rho0;
      plain += p.eta * inv * std::pow(rhoG, p.n) / (rho * rho) * (away / away.norm()) +
               0.5 * p.n * p.eta * inv * inv * std::pow(rhoG, p.n - 1) * toGoal;
    };
    for (const Radar& r : f.radars) add(r.position, r.killRadius);
    for (const SamSite& s : f.sams) add(s.position, 0.0);
    const Vec2 indexed = apfForce(f, index, p, q, goal);
    ASSERT_EQ(indexed.x(), plain.x()) << i;
    ASSERT_EQ(indexed.y(), plain.y()) << i;
  }
}

}  // namespace
}  // namespace uav::planner

#include "planner/threat_index.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>
#include <utility>

#include "planner/field_generators.h"
#include "planner/methods/paper/apf.h"
#include "planner/plan.h"
#include "random_field.h"

namespace uav::planner {
namespace {

/// Uniform draws in [lo, hi) from raw mt19937_64 output: the same on every machine (the
/// standard leaves <random>'s distributions to the library).
struct Draws {
  std::mt19937_64 rng;
  double operator()(double lo, double hi) {
    return lo + (hi - lo) * (double(rng() >> 11) / 9007199254740992.0);
  }
};

/// Segment i of a random set: from a point in [lo, hi]^2, mostly a flight step (up to 3 km),
/// every tenth a long piece (up to `longest` km), in any direction.
std::pair<Vec2, Vec2> randomSegment(Draws& u, int i, double lo, double hi, double longest) {
  const Vec2 a{u(lo, hi), u(lo, hi)};
  const double len = i % 10 == 0 ? u(0, longest) : u(0, 3);
  const double h = u(-std::numbers::pi, std::numbers::pi);
  return {a, a + len * Vec2(std::cos(h), std::sin(h))};
}

/// A change as the planner makes it, in the field and the index alike: a radar of kill radius
/// 50 km appended at `at`, then radar 1 removed (the last moves into its place).
void appendOneRemoveOne(ThreatField& f, ThreatIndex& index, const Vec2& at) {
  Radar r;
  r.position = at;
  r.killRadius = 50.0;
  f.radars.push_back(r);
  index.addRadar(r);
  f.radars[1] = f.radars.back();
  f.radars.pop_back();
  index.removeRadar(1);
}

TEST(ThreatIndex, LethalEqualsThePlainMarginOnRandomSegments) {
  for (int threats : {5, 40, 400}) {  // below and above the grid threshold
    const ThreatField f = testing::randomField(threats, threats, threats / 4, 4000.0, 10.0, 80.0);
    const ThreatIndex index(f, 150.0);
    Draws u{std::mt19937_64(threats)};
    int lethal = 0;
    for (int i = 0; i < 20000; ++i) {
      const auto [a, b] = randomSegment(u, i, -200, 4200, 2000);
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
    Draws u{std::mt19937_64(threats + 1)};
    for (int round = 0; round < 2; ++round) {
      for (int i = 0; i < 5000; ++i) {
        const auto [a, b] = randomSegment(u, i, -3000, 7000, 2000);
        ASSERT_EQ(index.radarMargin(a, b), f.radarMargin(a, b)) << threats << ", segment " << i;
      }
      appendOneRemoveOne(f, index, {u(0, 4000), u(0, 4000)});
    }
  }
}

TEST(ThreatIndex, ApfForceEqualsThePlainSumBitForBit) {
  const ThreatField f = testing::randomField(9, 300, 60, 4000.0, 10.0, 60.0);
  ApfParams p;
  const ThreatIndex index(f, p.rho0);
  Draws u{std::mt19937_64(3)};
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
    const Vec2 indexed = apfForce(index, p, q, goal);
    ASSERT_EQ(indexed.x(), plain.x()) << i;
    ASSERT_EQ(indexed.y(), plain.y()) << i;
  }
}

TEST(ThreatIndex, RadarMarginBelowIsExactBelowItsCapAndAtLeastItAbove) {
  // Uniform and clustered fields (whose voids leave segments far from every radar), caps from
  // below the segment's margin to far above it, before and after changes in place.
  for (FieldLayout layout : {FieldLayout::Uniform, FieldLayout::Clustered}) {
    ThreatField f = scaleField(7, 2000, layout);
    ThreatIndex index(f, 150.0);
    Draws u{std::mt19937_64(11)};
    int below = 0, above = 0;
    for (int round = 0; round < 2; ++round) {
      for (int i = 0; i < 4000; ++i) {
        const auto [a, b] = randomSegment(u, i, -500, 4500, 800);
        const double plain = f.radarMargin(a, b);
        // Caps around the margin (a few exactly at it) and anywhere up to 2000 km.
        const double cap = i % 7 == 0 ? plain : i % 2 == 0 ? plain + u(-50, 50) : u(-20, 2000);
        const double got = index.radarMarginBelow(
            a, b,
            [&](uint32_t k) {
              return killMargin(distancePointSegment(a, b, f.radars[k].position),
                                f.radars[k].killRadius);
            },
            cap);
        if (plain < cap) {
          ASSERT_EQ(got, plain) << "segment " << i << ", cap " << cap;
          ++below;
        } else {
          ASSERT_GE(got, cap) << "segment " << i << ", margin " << plain;
          ++above;
        }
      }
      appendOneRemoveOne(f, index, {u(0, 4000), u(0, 4000)});
    }
    EXPECT_GT(below, 1000);
    EXPECT_GT(above, 1000);
  }
}

/// A walk of `steps` steps of about `step` km from `from`, turning a little each step: a path
/// like an APF leg, or a long straight one.
Polyline walk(Draws& u, Vec2 from, int steps, double step) {
  Polyline path{from};
  double heading = u(-std::numbers::pi, std::numbers::pi);
  for (int i = 0; i < steps; ++i) {
    heading += u(-0.05, 0.05);
    path.push_back(path.back() + step * u(0.5, 1.0) * Vec2(std::cos(heading), std::sin(heading)));
  }
  return path;
}

TEST(ClearMargin, WithTheIndexIsEveryRadarFromEverySegmentBitForBit) {
  // The branch and bound over the segments must find the very least: on walks near and far
  // from the radars (a clustered field's voids), short and long, and paths that start and end
  // on a kill circle, left along the radius (whose circle does not count there).
  for (FieldLayout layout : {FieldLayout::Uniform, FieldLayout::Clustered}) {
    ThreatField f = scaleField(5, 1000, layout);
    const ThreatIndex index(f, 150.0);
    Draws u{std::mt19937_64(23)};
    for (int i = 0; i < 300; ++i) {
      const int steps = i % 3 == 0 ? 2 + int(u(0, 10)) : 50 + int(u(0, 800));
      Polyline path = walk(u, {u(0, 4000), u(0, 4000)}, steps, i % 5 == 0 ? 40.0 : 1.0);
      if (i % 4 == 0) {  // out of a kill circle along its radius, and into one at the end
        const Radar& r = f.radars[i % f.radars.size()];
        const Vec2 out = (path[1] - r.position).normalized();
        path[0] = r.position + r.killRadius * out;
        const Radar& s = f.radars[(i * 7 + 3) % f.radars.size()];
        const Vec2 in = (path[path.size() - 2] - s.position).normalized();
        path.back() = s.position + s.killRadius * in;
      }
      ASSERT_EQ(clearMargin(f, path, &index), clearMargin(f, path)) << "path " << i;
    }
  }
}

}  // namespace
}  // namespace uav::planner

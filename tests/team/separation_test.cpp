// Separation checked on flown tracks (separation.h): exact between samples, conflicts as spans.
#include "team/separation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace uav::team {
namespace {

using planner::Vec2;

/// A straight track from `from` at t0 to `to` at t1, sampled every `dt`.
TimedTrack line(Vec2 from, Vec2 to, double t0, double t1, double dt) {
  TimedTrack out;
  for (double t = t0; t < t1 - 1e-9; t += dt)
    out.push_back({t, from + (t - t0) / (t1 - t0) * (to - from)});
  out.push_back({t1, to});
  return out;
}

TEST(Separation, TwoUavsCrossingAtOnceMeetAndTheConflictSpansTheTimeTheyAreClose) {
  // Along x and along y at 1 km/s, both through the origin at t = 100: apart by sqrt(2) |t - 100|.
  const auto a = line({-100, 0}, {100, 0}, 0, 200, 7);
  const auto b = line({0, -100}, {0, 100}, 0, 200, 7);
  const SeparationReport r = checkSeparation({a, b}, 5.0);
  EXPECT_NEAR(r.minimumKm, 0.0, 1e-9);
  EXPECT_NEAR(r.minimumAtS, 100.0, 1e-9);  // between samples (98 and 105): found exactly
  ASSERT_EQ(r.conflicts.size(), 1u);
  EXPECT_NEAR(r.conflicts[0].fromS, 100 - 5 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(r.conflicts[0].toS, 100 + 5 / std::sqrt(2.0), 1e-9);
}

TEST(Separation, ParallelUavsKeepTheirDistanceAndOneNotYetFlyingIsNoConflict) {
  const auto a = line({0, 0}, {100, 0}, 0, 100, 4);
  const auto b = line({0, 3}, {100, 3}, 0, 100, 5);
  const SeparationReport r = checkSeparation({a, b}, 2.0);
  EXPECT_NEAR(r.minimumKm, 3.0, 1e-12);
  EXPECT_TRUE(r.conflicts.empty());
  // A third UAV on the first one's path, but only after it has left (hit its target at 100 s).
  const auto c = line({0, 0}, {100, 0}, 150, 250, 4);
  const SeparationReport later = checkSeparation({a, b, c}, 2.0);
  EXPECT_NEAR(later.minimumKm, 3.0, 1e-12);
  EXPECT_TRUE(later.conflicts.empty());
}

TEST(Separation, TheMinimumIsTheBruteForceOneAtAFineSampling) {
  std::mt19937 rng(5);
  auto unit = [&] { return rng() / 4294967296.0; };
  for (int i = 0; i < 50; ++i) {
    std::vector<TimedTrack> tracks;
    for (int u = 0; u < 3; ++u) {
      TimedTrack t;
      double time = 10 * unit();
      for (int k = 0; k < 12; ++k, time += 1 + 9 * unit())
        t.push_back({time, {50 * unit(), 50 * unit()}});
      tracks.push_back(t);
    }
    const SeparationReport r = checkSeparation(tracks, 4.0);
    // Brute force: every pair at 20,000 times over their common span.
    double brute = INFINITY;
    for (size_t a = 0; a < 3; ++a)
      for (size_t b = a + 1; b < 3; ++b) {
        const double from = std::max(tracks[a].front().timeS, tracks[b].front().timeS);
        const double to = std::min(tracks[a].back().timeS, tracks[b].back().timeS);
        for (int s = 0; s <= 20000 && from <= to; ++s) {
          const double t = from + (to - from) * s / 20000.0;
          auto at = [&](const TimedTrack& tr) {
            size_t k = 0;
            while (k + 1 < tr.size() && tr[k + 1].timeS < t) ++k;
            const double f = (t - tr[k].timeS) / (tr[k + 1].timeS - tr[k].timeS);
            return Vec2(tr[k].position +
                        std::clamp(f, 0.0, 1.0) * (tr[k + 1].position - tr[k].position));
          };
          brute = std::min(brute, (at(tracks[a]) - at(tracks[b])).norm());
        }
      }
    EXPECT_LE(r.minimumKm, brute + 1e-9) << i;  // exact is never above a sampled minimum
    EXPECT_GE(r.minimumKm, brute - 0.05) << i;  // and the fine sampling comes close to it
    for (const SeparationConflict& c : r.conflicts) {
      EXPECT_LT(c.closestKm, 4.0);
      EXPECT_LE(c.fromS, c.closestAtS + 1e-9);
      EXPECT_GE(c.toS, c.closestAtS - 1e-9);
    }
  }
}

TEST(Separation, SamplesOutOfTimeOrderAreRefused) {
  const TimedTrack bad{{10, {0, 0}}, {5, {1, 1}}};
  EXPECT_THROW(checkSeparation({bad, bad}, 1.0), std::invalid_argument);
  EXPECT_EQ(checkSeparation({}, 1.0).minimumKm, INFINITY);
}

}  // namespace
}  // namespace uav::team

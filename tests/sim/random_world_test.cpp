// Property tests over random missions: whatever the threats, targets, moves and events, a run
// ends (no hang), never enters a kill zone in force, never turns beyond the limit, and is
// deterministic.
#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>
#include <random>

#include "sanitized.h"
#include "seeded_draw.h"
#include "sim/summary.h"
#include "sim/world.h"

namespace uav::sim {
namespace {

using uav::seeded::Draw;

// A random but valid scenario: targets and the start outside every kill zone.
Scenario randomScenario(uint64_t seed) {
  Draw d(seed);
  Scenario sc;
  sc.name = "random-" + std::to_string(seed);
  const double size = d.uniform(300, 3000);
  sc.threats.battlefield = planner::Rect{{0, 0}, {size, size}};
  const int radars = d.below(25);
  for (int i = 0; i < radars; ++i) {
    sc.threats.radars.push_back({"R" + std::to_string(i),
                                 {d.uniform(0, size), d.uniform(0, size)},
                                 d.uniform(0, 0.08 * size),
                                 d.uniform(1e6, 1e10)});
  }
  for (int i = 0, n = d.below(6); i < n; ++i) {
    planner::SamSite s;
    s.id = "S" + std::to_string(i);
    s.position = {d.uniform(0, size), d.uniform(0, size)};
    s.relativeHeight = d.uniform(0, 10);
    s.gain = d.uniform(0, 1000);
    s.range = d.uniform(0, 0.1 * size);
    sc.threats.sams.push_back(s);
  }
  auto freePoint = [&] {
    for (int tries = 0; tries < 1000; ++tries) {
      const Vec2 p{d.uniform(0, size), d.uniform(0, size)};
      if (sc.threats.radarMargin(p) > 1.0) return p;
    }
    return Vec2{0.0, 0.0};  // practically unreachable; a corner may still lie in a zone
  };
  sc.uav.start = freePoint();
  sc.uav.headingRad = d.below(2) ? NAN : d.uniform(-std::numbers::pi, std::numbers::pi);
  sc.uav.speed = d.uniform(0.1, 0.5);
  sc.uav.maxTurnRad = d.uniform(20, 90) * std::numbers::pi / 180.0;
  sc.uav.sensingRange = d.below(2) ? INFINITY : d.uniform(50, size);
  sc.planner.apf.maxTurn = sc.uav.maxTurnRad * sc.planner.apf.step;
  sc.planner.k = d.uniform(0, 1);
  for (int i = 0, n = 1 + d.below(3); i < n; ++i) {
    TargetSpec t;
    t.id = "T" + std::to_string(i);
    t.position = freePoint();
    double at = 0;
    for (int m = 0, moves = d.below(3); m < moves; ++m) {
      at += d.uniform(100, 3000);
      TargetMove mv;
      mv.atTime = at;
      mv.to = freePoint();
      t.moves.push_back(mv);
    }
    sc.targets.push_back(t);
  }
  if (d.below(2)) {
    ThreatEvent e;
    e.kind = ThreatEvent::Kind::SetWeight;
    e.atTime = d.uniform(0, 3000);
    e.k = d.uniform(0, 1);
    sc.events.push_back(e);
  }
  if (d.below(2)) {
    ThreatEvent e;
    e.kind = ThreatEvent::Kind::AddRadar;
    e.atTime = d.uniform(0, 3000);
    e.radar = {"P", {d.uniform(0, size), d.uniform(0, size)}, d.uniform(0, 0.05 * size), 1e8};
    sc.events.push_back(e);
  }
  std::stable_sort(sc.events.begin(), sc.events.end(),
                   [](const ThreatEvent& a, const ThreatEvent& b) { return a.atTime < b.atTime; });
  sc.sim.dt = d.uniform(1, 20);
  sc.sim.timeLimit = 40000;
  return sc;
}

// Seeds alternate between the two methods: odd seeds the paper's, even seeds the refined one.
planner::Method methodOf(uint64_t seed) {
  return seed % 2 ? planner::Method::Paper : planner::Method::Refined;
}

struct Tally {
  int hitAll = 0, noPath = 0, timeLimit = 0, destroyed = 0;
};

// Runs one mission step by step and checks what must hold whatever the draw.
void checkMission(uint64_t seed, Tally& tally) {
  Scenario sc = randomScenario(seed);
  sc.planner.method = methodOf(seed);
  World w(sc);
  const std::string what = "seed " + std::to_string(seed) + " (" +
                           std::string(planner::toString(sc.planner.method)) + ")";
  std::vector<bool> wasHit(sc.targets.size(), false);
  size_t guard = 0;
  while (!w.done()) {
    ASSERT_LT(++guard, 100000u) << what << " does not end";
    w.step();
    // Checked apart from the world's own accounting: the UAV's position after every step is
    // outside every kill zone, unless a radar popped up on it and the run ended there.
    if (w.outcome() != Outcome::Destroyed) {
      ASSERT_FALSE(w.threats().inKillZone(w.uav().position)) << what << " t=" << w.time();
    }
    // A hit is claimed only with the UAV within the hit radius of the target's true position.
    for (size_t i = 0; i < wasHit.size(); ++i) {
      const TargetState& t = w.targets()[i];
      if (t.hit && !wasHit[i]) {
        EXPECT_LE((t.position - w.uav().position).norm(), sc.uav.hitRadius + 1e-9)
            << what << " target " << i;
        EXPECT_EQ(t.hitTime, w.time()) << what;
      }
      wasHit[i] = t.hit;
    }
  }
  // Every flown sub-step (the track between step ends curves, so the chord is no test) kept
  // out of the kill zones of the field of its time, unless one popped up too close ahead.
  if (w.outcome() != Outcome::Destroyed) {
    EXPECT_GT(w.minRadarMargin(), 0.0) << what;
  }
  EXPECT_LE(w.maxTurnPerKm(), sc.uav.maxTurnRad + 1e-9) << what;
  switch (w.outcome()) {
    case Outcome::AllTargetsHit:
      ++tally.hitAll;
      for (size_t i = 0; i < wasHit.size(); ++i) EXPECT_TRUE(wasHit[i]) << what;
      break;
    case Outcome::NoSafePath:
      ++tally.noPath;
      EXPECT_FALSE(w.recording().outcomeReason.empty()) << what;
      break;
    case Outcome::TimeLimit:
      ++tally.timeLimit;
      // A long mission, not a stuck UAV: it flew at its speed the whole time.
      EXPECT_GE(w.distanceFlown(), 0.9 * sc.uav.speed * w.time()) << what;
      break;
    case Outcome::Destroyed:
      ++tally.destroyed;
      EXPECT_TRUE(w.recording().destroyed.has_value()) << what;
      EXPECT_TRUE(w.threats().inKillZone(w.uav().position)) << what;
      break;
    case Outcome::UnreachableWithTurnLimit:  // its own tests: tests/sim/turn_limit_test.cpp
    case Outcome::Running:
    case Outcome::Interrupted:
      ADD_FAILURE() << what << " ended as " << toString(w.outcome()) << ": "
                    << w.recording().outcomeReason;
      break;
  }
}

// 1,000 missions, 500 per method (100 in a sanitized build, tests/sanitized.h): every run
// ends, safely, within the turn limit, and every hit is real.
TEST(RandomWorld, AThousandMissionsEndSafelyWithinTheTurnLimit) {
  Tally tally;
  const int missions = volumeCases(1000);
  for (uint64_t seed = 1; seed <= static_cast<uint64_t>(missions); ++seed) {
    checkMission(seed, tally);
    if (HasFatalFailure()) return;
  }
  // Most random missions are feasible (983 of 1,000 hit every target when this was written);
  // the others must say why they are not.
  EXPECT_GE(tally.hitAll, 0.9 * missions) << "no safe path " << tally.noPath << ", time limit "
                                          << tally.timeLimit << ", destroyed " << tally.destroyed;
  std::printf("random missions: %d all hit, %d no safe path, %d time limit, %d destroyed\n",
              tally.hitAll, tally.noPath, tally.timeLimit, tally.destroyed);
}

// The same scenario gives the same run twice, with either method.
TEST(RandomWorld, RunsAreDeterministic) {
  for (uint64_t seed = 1001; seed <= 1000 + static_cast<uint64_t>(volumeCases(60)); ++seed) {
    Scenario sc = randomScenario(seed);
    sc.planner.method = methodOf(seed);
    World a(sc), b(sc);
    a.run();
    b.run();
    EXPECT_EQ(a.recording().stateHashes, b.recording().stateHashes) << "seed " << seed;
  }
}

// The refined method refines its candidates in parallel: one thread or two, the same run.
TEST(RandomWorld, RefinedRunsDoNotDependOnTheThreadCount) {
  for (uint64_t seed = 1102; seed <= 1100 + 2 * static_cast<uint64_t>(volumeCases(30)); seed += 2) {
    Scenario one = randomScenario(seed);
    one.planner.method = planner::Method::Refined;
    Scenario two = one;
    one.planner.refined.threads = 1;
    two.planner.refined.threads = 2;
    World a(one), b(two);
    a.run();
    b.run();
    EXPECT_EQ(a.recording().stateHashes, b.recording().stateHashes) << "seed " << seed;
  }
}

}  // namespace
}  // namespace uav::sim

// Property tests over random missions: whatever the threats, targets, moves and events, a run
// ends (no hang), never enters a kill zone in force, never turns beyond the limit, and is
// deterministic.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "sim/summary.h"
#include "sim/world.h"

namespace uav::sim {
namespace {

class Draw {
 public:
  explicit Draw(uint64_t seed) : rng_(seed) {}
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(rng_() >> 11) / 9007199254740992.0);
  }
  int below(int n) { return static_cast<int>(rng_() % static_cast<uint64_t>(n)); }

 private:
  std::mt19937_64 rng_;
};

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
  sc.uav.headingRad = d.below(2) ? NAN : d.uniform(-M_PI, M_PI);
  sc.uav.speed = d.uniform(0.1, 0.5);
  sc.uav.maxTurnRad = d.uniform(20, 90) * M_PI / 180.0;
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

TEST(RandomWorld, EveryRunEndsSafelyWithinTheTurnLimit) {
  int hitAll = 0, noPath = 0, timeLimit = 0, destroyed = 0;
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    World w(randomScenario(seed));
    const double limit = w.scenario().uav.maxTurnRad;
    Vec2 prev = w.uav().position;
    size_t guard = 0;
    while (!w.done()) {
      ASSERT_LT(++guard, 100000u) << "seed " << seed << " does not end";
      const bool poppedUpOnUs = w.threats().inKillZone(w.uav().position);
      w.step();
      // A radar that pops up over the UAV destroys it: the run ends there.
      if (poppedUpOnUs || w.threats().inKillZone(prev)) continue;
      EXPECT_GT(w.threats().radarMargin(prev, w.uav().position), 0.0)
          << "seed " << seed << " t=" << w.time();
      prev = w.uav().position;
    }
    EXPECT_LE(w.maxTurnPerKm(), limit + 1e-9) << "seed " << seed;
    switch (w.outcome()) {
      case Outcome::AllTargetsHit:
        ++hitAll;
        break;
      case Outcome::NoSafePath:
        ++noPath;
        EXPECT_FALSE(w.recording().outcomeReason.empty());
        break;
      case Outcome::TimeLimit:
        ++timeLimit;
        // A long mission, not a stuck UAV: it flew at its speed the whole time.
        EXPECT_GE(w.distanceFlown(), 0.9 * w.scenario().uav.speed * w.time()) << "seed " << seed;
        break;
      case Outcome::Destroyed:
        ++destroyed;
        EXPECT_TRUE(w.recording().destroyed.has_value()) << "seed " << seed;
        EXPECT_TRUE(w.threats().inKillZone(w.uav().position)) << "seed " << seed;
        break;
      case Outcome::Running:
      case Outcome::Interrupted:
        ADD_FAILURE() << "seed " << seed << " ended as " << toString(w.outcome());
        break;
    }
  }
  // Most random missions are feasible; the others must say why they are not.
  EXPECT_GE(hitAll, 25) << "no safe path " << noPath << ", time limit " << timeLimit;
  std::printf("random missions: %d all hit, %d no safe path, %d time limit, %d destroyed\n",
              hitAll, noPath, timeLimit, destroyed);
}

TEST(RandomWorld, RunsAreDeterministic) {
  for (uint64_t seed = 41; seed <= 46; ++seed) {
    World a(randomScenario(seed)), b(randomScenario(seed));
    a.run();
    b.run();
    EXPECT_EQ(a.recording().stateHashes, b.recording().stateHashes) << "seed " << seed;
  }
}

}  // namespace
}  // namespace uav::sim

#pragma once
// Random but valid team missions for the property tests (random_team_test.cpp) and bench_team:
// 2 to 6 UAVs on a small field, moving targets (some needing two UAVs at once), pop-up radars,
// losses and targets that appear.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "scenario/scenario.h"
#include "seeded_draw.h"

namespace uav::team::testing {

using uav::seeded::Draw;

inline sim::Scenario randomTeamMission(uint64_t seed) {
  using planner::Vec2;
  Draw d(seed);
  sim::Scenario sc;
  sc.name = "random-team-" + std::to_string(seed);
  sc.isTeam = true;
  const double size = d.uniform(200, 800);
  sc.threats.battlefield = planner::Rect{{0, 0}, {size, size}};
  for (int i = 0, n = d.below(12); i < n; ++i)
    sc.threats.radars.push_back({"R" + std::to_string(i),
                                 {d.uniform(0, size), d.uniform(0, size)},
                                 d.uniform(0, 0.07 * size),
                                 d.uniform(1e6, 1e10)});
  auto freePoint = [&] {
    for (int tries = 0; tries < 1000; ++tries) {
      const Vec2 p{d.uniform(0.02 * size, 0.98 * size), d.uniform(0.02 * size, 0.98 * size)};
      if (sc.threats.radarMargin(p) > 5.0) return p;
    }
    return Vec2{1.0, 1.0};
  };
  sc.team.minSeparationKm = d.uniform(0.5, 3.0);
  const int uavs = 2 + d.below(5);
  double tightest = INFINITY;
  for (int i = 0; i < uavs; ++i) {
    sim::UavSpec u;
    u.id = "U" + std::to_string(i);
    u.start = freePoint();
    for (int tries = 0; tries < 100; ++tries) {  // apart, as the loader wants
      bool apart = true;
      for (const sim::UavSpec& o : sc.uavs)
        apart = apart && (o.start - u.start).norm() >= sc.team.minSeparationKm;
      if (apart) break;
      u.start = freePoint();
    }
    u.headingRad = d.uniform(-std::numbers::pi, std::numbers::pi);
    u.speed = d.uniform(0.15, 0.4);
    u.minSpeed = d.below(2) ? u.speed : u.speed * d.uniform(0.6, 1.0);
    u.maxSpeed = u.minSpeed == u.speed ? u.speed : u.speed * d.uniform(1.0, 1.4);
    u.maxTurnRad = d.uniform(30, 90) * std::numbers::pi / 180.0;
    u.sensingRange = d.below(2) ? INFINITY : d.uniform(50, size);
    tightest = std::min(tightest, u.maxTurnRad);
    sc.uavs.push_back(u);
  }
  sc.uav = sc.uavs.front();
  sc.planner.apf.maxTurn = tightest * sc.planner.apf.step;
  sc.planner.k = d.uniform(0, 1);
  sc.team.objective = d.below(2) ? sim::TeamObjective::Makespan : sim::TeamObjective::TotalCost;
  sc.team.sensing = d.below(2) ? sim::TeamSensing::Shared : sim::TeamSensing::Private;
  auto randomTarget = [&](const std::string& id, double from) {
    sim::TargetSpec t;
    t.id = id;
    t.position = freePoint();
    t.requiredUavs = d.below(4) == 0 ? 2 : 1;
    t.windowS = d.uniform(10, 60);
    double at = from;
    for (int m = 0, moves = d.below(3); m < moves; ++m) {
      at += d.uniform(100, 1500);
      sim::TargetMove mv;
      mv.atTime = at;
      mv.to = freePoint();
      t.moves.push_back(mv);
    }
    return t;
  };
  for (int i = 0, n = 1 + d.below(6); i < n; ++i)
    sc.targets.push_back(randomTarget("T" + std::to_string(i), 0.0));
  if (d.below(2)) {
    sim::ThreatEvent e;
    e.kind = sim::ThreatEvent::Kind::AddRadar;
    e.atTime = d.uniform(0, 2000);
    e.radar = {"P", {d.uniform(0, size), d.uniform(0, size)}, d.uniform(0, 0.06 * size), 1e8};
    sc.events.push_back(e);
  }
  if (d.below(3) == 0) {
    sim::ThreatEvent e;
    e.kind = sim::ThreatEvent::Kind::UavLost;
    e.atTime = d.uniform(0, 2000);
    e.uavId = sc.uavs[d.below(uavs)].id;
    sc.events.push_back(e);
  }
  if (d.below(3) == 0) {
    sim::ThreatEvent e;
    e.kind = sim::ThreatEvent::Kind::AddTarget;
    e.atTime = d.uniform(0, 2000);
    e.target = randomTarget("A0", e.atTime);
    sc.events.push_back(e);
  }
  std::stable_sort(
      sc.events.begin(), sc.events.end(),
      [](const sim::ThreatEvent& a, const sim::ThreatEvent& b) { return a.atTime < b.atTime; });
  sc.sim.dt = d.uniform(1, 8);
  sc.sim.timeLimit = 30000;
  return sc;
}

}  // namespace uav::team::testing

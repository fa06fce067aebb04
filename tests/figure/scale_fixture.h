#pragma once
// Missions across the seeded scale fields (planner/field_generators.h), for the density tests,
// goldens and the density demo: the UAV starts at (200, 200), its one target sits at
// (3800, 3800) and moves once, mid-flight, to a free point farther west, so the figure shows an
// initial (green) and a replanned (red) track through the whole field.
#include <algorithm>
#include <cstdint>
#include <string>

#include "planner/field_generators.h"
#include "scenario/scenario.h"
#include "sim/world.h"

namespace uav::testing {

/// The first point west of (3400, 3800), in 5 km steps, clear of every kill zone by the largest
/// kill radius: where the target moves to (deterministic for a given field).
inline planner::Vec2 freePointWestOfGoal(const planner::ThreatField& f) {
  double largest = 0.0;
  for (const planner::Radar& r : f.radars) largest = std::max(largest, r.killRadius);
  for (double x = 3400.0; x > 2000.0; x -= 5.0) {
    const planner::Vec2 p(x, 3800.0);
    if (f.radarMargin(p) > largest) return p;
  }
  return {3780.0, 3800.0};  // within the generator's clear circle around (3800, 3800)
}

/// A mission across scaleField(seed, radars, Uniform).
inline sim::Scenario scaleScenario(int radars, uint64_t seed) {
  sim::Scenario sc;
  sc.name = "uniform-" + std::to_string(radars);
  sc.threats = planner::scaleField(seed, radars, planner::FieldLayout::Uniform);
  sc.uav.start = {200.0, 200.0};
  sc.planner.apf.maxTurn = sc.uav.maxTurnRad * sc.planner.apf.step;  // as the loader sets it
  sim::TargetSpec t;
  t.id = "T1";
  t.position = {3800.0, 3800.0};
  sim::TargetMove move;
  move.atTime = 8000.0;  // s: 2000 km along, about half way
  move.to = freePointWestOfGoal(sc.threats);
  t.moves.push_back(move);
  sc.targets.push_back(t);
  return sc;
}

/// The mission across a scale field, run to its end (at 100,000 threats about 5 s: the planner's
/// build, two plans, the flight).
inline sim::World finishedScaleWorld(int radars, uint64_t seed) {
  sim::World w(scaleScenario(radars, seed));
  w.run();
  return w;
}

}  // namespace uav::testing

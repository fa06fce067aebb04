// The team's allocation (docs/teams.md): exact against fast (the gap and the time) on seeded
// instances, the time against team and target count up to 20 UAVs x 50 targets, and the leg
// costs a team's allocation starts from (one roadmap search per point).
//   build/bench_team
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "planner/leg_costs.h"
#include "planner/planner.h"
#include "scenario/scenario.h"
#include "team/allocation.h"
#include "team/seeded_costs.h"
#include "team/team_costs.h"
#include "team/team_world.h"

namespace {

using uav::team::Allocation;
using uav::team::LegCosts;
using uav::team::Objective;

constexpr int kInstances = 20;

/// kInstances seeded instances in a 1,000 km square (seeded_costs.h), all legs possible.
std::vector<LegCosts> instances(const benchmark::State& state) {
  std::vector<LegCosts> all;
  for (int i = 0; i < kInstances; ++i)
    all.push_back(
        uav::team::test::seededCosts(100 + i, state.range(0), state.range(1), 1000.0, false));
  return all;
}

Objective objectiveOf(const benchmark::State& state) {
  return state.range(2) ? Objective::Makespan : Objective::TotalCost;
}

void BM_Exact(benchmark::State& state) {
  const std::vector<LegCosts> all = instances(state);
  size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(allocateExact(all[i++ % all.size()], objectiveOf(state)).value);
}

/// The fast method's time, and (where the exact one can be run) its gap over the optimum on the
/// same instances: mean and worst, in per cent.
void BM_Fast(benchmark::State& state) {
  const std::vector<LegCosts> all = instances(state);
  size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(allocateFast(all[i++ % all.size()], objectiveOf(state)).value);
  if (static_cast<size_t>(state.range(1)) > uav::team::kExactMaxTargets) return;
  double sum = 0.0, worst = 0.0;
  for (const LegCosts& c : all) {
    const double fast = allocateFast(c, objectiveOf(state)).value;
    const double best = allocateExact(c, objectiveOf(state)).value;
    const double gap = best > 0.0 ? 100.0 * (fast / best - 1.0) : 0.0;
    sum += gap;
    worst = std::max(worst, gap);
  }
  state.counters["gap_mean_pct"] = sum / all.size();
  state.counters["gap_worst_pct"] = worst;
}

void exactSizes(benchmark::internal::Benchmark* b) {
  for (int objective : {0, 1})
    for (auto [u, t] : {std::pair{2, 4}, {3, 6}, {4, 8}, {4, 10}, {4, 12}, {8, 12}})
      b->Args({u, t, objective});
  b->ArgNames({"uavs", "targets", "makespan"});
}

void fastSizes(benchmark::internal::Benchmark* b) {
  for (int objective : {0, 1})
    for (auto [u, t] :
         {std::pair{2, 4}, {3, 6}, {4, 8}, {4, 10}, {4, 12}, {8, 12}, {10, 25}, {20, 50}})
      b->Args({u, t, objective});
  b->ArgNames({"uavs", "targets", "makespan"});
}

/// The costs an allocation of the paper's field starts from: `points` points (UAV starts and
/// targets) outside every kill zone, all pairs by one roadmap search per point.
void BM_PaperLegCosts(benchmark::State& state) {
  const uav::sim::Scenario sc =
      uav::sim::loadScenario(std::string(UAVSIM_SOURCE_DIR) + "/scenarios/paper-fig4.json");
  const uav::planner::Planner planner(sc.threats, sc.planner);
  std::mt19937 rng(7);
  std::vector<uav::planner::Vec2> points;
  while (points.size() < static_cast<size_t>(state.range(0))) {
    const uav::planner::Vec2 p(4000.0 * (rng() / 4294967296.0), 4000.0 * (rng() / 4294967296.0));
    if (sc.threats.radarMargin(p) > 0.0) points.push_back(p);
  }
  for (auto _ : state) benchmark::DoNotOptimize(uav::planner::legEstimates(planner, points).size());
}

/// The exactness target: on 200 seeded teams of the paper's field (1-4 UAVs at free
/// points, 1-8 free targets, costs from the planner), the exact allocation equals enumeration.
/// Counters: instances, mismatches (should be 0), the slowest exact allocation (ms; the costs'
/// search not counted) and the slowest enumeration.
void BM_PaperExactAgainstEnumeration(benchmark::State& state) {
  const uav::sim::Scenario sc =
      uav::sim::loadScenario(std::string(UAVSIM_SOURCE_DIR) + "/scenarios/paper-fig4.json");
  const uav::planner::Planner planner(sc.threats, sc.planner);
  std::mt19937 rng(2026);
  auto freePoint = [&] {
    for (;;) {
      const uav::planner::Vec2 p(4000.0 * (rng() / 4294967296.0), 4000.0 * (rng() / 4294967296.0));
      if (sc.threats.radarMargin(p) > 0.0) return p;
    }
  };
  int mismatches = 0, instances = 0;
  double slowestExact = 0.0, slowestEnumeration = 0.0;
  for (auto _ : state) {
    for (int i = 0; i < 200; ++i, ++instances) {
      const size_t uavs = 1 + i % 4, targets = 1 + (i / 4) % 8;
      std::vector<uav::team::TeamMember> team;
      for (size_t u = 0; u < uavs; ++u) team.push_back({freePoint(), 0.15 + 0.1 * (rng() % 3)});
      std::vector<uav::planner::Vec2> goals;
      for (size_t t = 0; t < targets; ++t) goals.push_back(freePoint());
      const Objective o = i % 2 ? Objective::Makespan : Objective::TotalCost;
      const LegCosts c = uav::team::teamLegCosts(planner, team, goals, o);
      auto t0 = std::chrono::steady_clock::now();
      const double exact = allocateExact(c, o).value;
      auto t1 = std::chrono::steady_clock::now();
      const double best = uav::team::test::bestByEnumeration(c, o);
      auto t2 = std::chrono::steady_clock::now();
      slowestExact =
          std::max(slowestExact, std::chrono::duration<double, std::milli>(t1 - t0).count());
      slowestEnumeration =
          std::max(slowestEnumeration, std::chrono::duration<double, std::milli>(t2 - t1).count());
      if (!(std::abs(exact - best) <= 1e-9 * best)) ++mismatches;
    }
  }
  state.counters["instances"] = instances;
  state.counters["mismatches"] = mismatches;
  state.counters["slowest_exact_ms"] = slowestExact;
  state.counters["slowest_enumeration_ms"] = slowestEnumeration;
}

}  // namespace

/// The re-allocation target: on the paper's field, a team of 8 UAVs and 20 targets at
/// seeded free points; at the third step a target moves (seen at once) or a UAV is lost. The
/// time is that step's: the new allocation (costs and method) and every replan it causes, with
/// the step's flight. Counter: the replans of that step.
void BM_TeamReallocation(benchmark::State& state) {
  const bool loss = state.range(0) == 1;
  uav::sim::Scenario sc =
      uav::sim::loadScenario(std::string(UAVSIM_SOURCE_DIR) + "/scenarios/paper-fig4.json");
  std::mt19937 rng(2027);
  const uav::planner::Rect& field = sc.threats.battlefield;
  auto freePoint = [&] {
    for (;;) {
      const uav::planner::Vec2 p(
          field.min.x() + (field.max.x() - field.min.x()) * (rng() / 4294967296.0),
          field.min.y() + (field.max.y() - field.min.y()) * (rng() / 4294967296.0));
      if (sc.threats.radarMargin(p) > 5.0) return p;
    }
  };
  sc.isTeam = true;
  sc.team.objective = uav::sim::TeamObjective::Makespan;
  sc.uavs.clear();
  for (int u = 0; u < 8; ++u) {
    uav::sim::UavSpec spec = sc.uav;
    spec.id = "U" + std::to_string(u);
    spec.start = freePoint();
    sc.uavs.push_back(spec);
  }
  sc.targets.clear();
  for (int t = 0; t < 20; ++t) sc.targets.push_back({"T" + std::to_string(t), freePoint(), {}});
  const double at = 2 * sc.sim.dt;
  if (loss) {
    uav::sim::ThreatEvent e;
    e.kind = uav::sim::ThreatEvent::Kind::UavLost;
    e.atTime = at;
    e.uavId = "U0";
    sc.events = {e};
  } else {
    sc.targets[0].moves.push_back({at, freePoint(), 0.0, 0.0});
  }
  size_t replans = 0;
  for (auto _ : state) {
    state.PauseTiming();
    uav::team::TeamWorld w(sc);
    w.step();
    w.step();
    size_t before = 0;
    for (const auto& u : w.uavs()) before += u.recording.replans.size();
    state.ResumeTiming();
    w.step();
    state.PauseTiming();
    size_t after = 0;
    for (const auto& u : w.uavs()) after += u.recording.replans.size();
    replans = after - before;
    if (w.recording().allocations.size() != 2) state.SkipWithError("no re-allocation at step 3");
    state.ResumeTiming();
  }
  state.counters["replans"] = static_cast<double>(replans);
}

BENCHMARK(BM_Exact)->Apply(exactSizes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Fast)->Apply(fastSizes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperLegCosts)->Arg(12)->Arg(70)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperExactAgainstEnumeration)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TeamReallocation)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();

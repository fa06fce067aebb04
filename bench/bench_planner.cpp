// Planner speed: roadmap construction, one plan, and a replan after a k change, on the paper
// scenario and on random fields of growing size; the refined method's corridor graph and plans.
// Results: docs/performance.md.
#include <benchmark/benchmark.h>

#include <random>

#include "compare/fields.h"
#include "planner/corridor/corridor_graph.h"
#include "planner/planner.h"
#include "scenario/scenario.h"

namespace {

using uav::planner::Planner;
using uav::planner::PlannerParams;
using uav::planner::ThreatField;
using uav::planner::Vec2;

const uav::sim::Scenario& paper() {
  static const uav::sim::Scenario sc =
      uav::sim::loadScenario(UAVSIM_SOURCE_DIR "/scenarios/paper-fig4.json");
  return sc;
}

ThreatField randomField(int radars, uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto u = [&](double lo, double hi) {
    return lo + (hi - lo) * (double(rng() >> 11) / 9007199254740992.0);
  };
  ThreatField f;
  f.battlefield = uav::planner::Rect{{0, 0}, {4000, 4000}};
  for (int i = 0; i < radars; ++i)
    f.radars.push_back({"R" + std::to_string(i), {u(200, 3800), u(200, 3800)}, u(10, 40), 1e10});
  return f;
}

void BM_PaperRoadmapBuild(benchmark::State& state) {
  for (auto _ : state) {
    Planner p(paper().threats, paper().planner);
    benchmark::DoNotOptimize(p.roadmap().edges.size());
  }
}
BENCHMARK(BM_PaperRoadmapBuild)->Unit(benchmark::kMicrosecond);

void BM_PaperPlanToTarget1(benchmark::State& state) {
  const Planner p(paper().threats, paper().planner);
  for (auto _ : state) {
    auto plan = p.plan({paper().uav.start, paper().targets[0].position, paper().uav.headingRad});
    benchmark::DoNotOptimize(plan.total);
  }
}
BENCHMARK(BM_PaperPlanToTarget1)->Unit(benchmark::kMillisecond);

void BM_PaperReplanAfterKChange(benchmark::State& state) {
  Planner p(paper().threats, paper().planner);
  double k = 0.2;
  for (auto _ : state) {
    p.setWeight(k);
    k = k < 0.5 ? 0.8 : 0.2;
    auto plan = p.plan({paper().uav.start, paper().targets[0].position, paper().uav.headingRad});
    benchmark::DoNotOptimize(plan.total);
  }
}
BENCHMARK(BM_PaperReplanAfterKChange)->Unit(benchmark::kMillisecond);

void BM_RandomFieldBuildAndPlan(benchmark::State& state) {
  const ThreatField f = randomField(static_cast<int>(state.range(0)), 42);
  for (auto _ : state) {
    Planner p(f, PlannerParams{});
    auto plan = p.plan({{10, 10}, {3990, 3990}});
    benchmark::DoNotOptimize(plan.total);
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_RandomFieldBuildAndPlan)
    ->RangeMultiplier(4)
    ->Range(16, 4096)
    ->Unit(benchmark::kMillisecond)
    ->Complexity();

// The refined method: its corridor graph (built once per threat field, on the first refined
// plan), then plans with it built.
void BM_PaperCorridorGraphBuild(benchmark::State& state) {
  for (auto _ : state) {
    Planner p(paper().threats, paper().planner);
    benchmark::DoNotOptimize(p.corridors().arcCount() + 0);  // an rvalue: see bench_compare.cpp
  }
}
BENCHMARK(BM_PaperCorridorGraphBuild)->Unit(benchmark::kMillisecond);

void BM_PaperRefinedPlanToTarget(benchmark::State& state) {
  uav::sim::Scenario sc = paper();
  sc.planner.method = uav::planner::Method::Refined;
  const Planner p(sc.threats, sc.planner);
  p.corridors();
  const Vec2 goal = sc.targets[static_cast<size_t>(state.range(0))].position;
  for (auto _ : state) {
    auto plan = p.plan({sc.uav.start, goal, sc.uav.headingRad});
    benchmark::DoNotOptimize(plan.path.size() + 0);
  }
}
BENCHMARK(BM_PaperRefinedPlanToTarget)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

/// The comparison's density fields (bench/compare/fields.h): a third of the field in kill zones.
void BM_DensityFieldCorridorGraphBuild(benchmark::State& state) {
  const auto problem = uav::compare::densityProblem(7, static_cast<int>(state.range(0)));
  size_t arcs = 0;
  for (auto _ : state) {
    Planner p(problem.field, problem.params);
    arcs = p.corridors().arcCount();
    benchmark::DoNotOptimize(arcs + 0);
  }
  state.counters["arcs"] = static_cast<double>(arcs);
}
BENCHMARK(BM_DensityFieldCorridorGraphBuild)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

void BM_DensityFieldRefinedPlan(benchmark::State& state) {
  auto problem = uav::compare::densityProblem(7, static_cast<int>(state.range(0)));
  problem.params.method = uav::planner::Method::Refined;
  const Planner p(problem.field, problem.params);
  p.corridors();
  for (auto _ : state) {
    auto plan = p.plan({problem.start, problem.goal});
    benchmark::DoNotOptimize(plan.path.size() + 0);
  }
}
BENCHMARK(BM_DensityFieldRefinedPlan)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

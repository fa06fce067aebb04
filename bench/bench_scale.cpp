// Scale: the planner on seeded uniform and clustered fields of 10 to 100,000 radars (plus a
// quarter as many SAM sites), at the density of 1,000 radars in 4000 km (field_generators.h).
// Phases: the roadmap with its edge costs (Voronoi diagram, kill-zone tests, threat sums), one
// plan from (200, 200) to (3800, 3800) with each method, a replan after the target moves.
// Results and the command: docs/performance.md ("Scale").
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "delaunay_floor.h"
#include "figure/mission_scene.h"
#include "planner/cost/edge_cost.h"
#include "planner/field_generators.h"
#include "planner/planner.h"
#include "render/figure_renderer.h"
#include "scale_fixture.h"
#include "scale_scenario.h"
#include "scenario/scenario.h"
#include "sim/world.h"

namespace {

using uav::planner::FieldLayout;
using uav::planner::Method;
using uav::planner::Planner;
using uav::planner::PlannerParams;
using uav::planner::ThreatField;
using uav::planner::Vec2;

const ThreatField& field(int radars, FieldLayout layout) {
  static std::map<std::pair<int, FieldLayout>, ThreatField> cache;
  auto it = cache.find({radars, layout});
  if (it == cache.end()) {
    it = cache
             .emplace(std::pair{radars, layout},
                      uav::planner::scaleField(800 + radars, radars, layout))
             .first;
  }
  return it->second;
}

FieldLayout layoutOf(const benchmark::State& state) {
  return state.range(1) == 0 ? FieldLayout::Uniform : FieldLayout::Clustered;
}

const Planner& planner(int radars, FieldLayout layout) {
  static std::map<std::pair<int, FieldLayout>, std::unique_ptr<Planner>> cache;
  auto& p = cache[{radars, layout}];
  if (!p) {
    PlannerParams params;
    params.k = 0.5;
    p = std::make_unique<Planner>(field(radars, layout), params);
  }
  return *p;
}

/// The same with the refined method's corridor graph built (once per field, outside the timing).
const Planner& plannerWithCorridors(int radars, FieldLayout layout) {
  const Planner& p = planner(radars, layout);
  p.corridors();
  return p;
}

/// Runs `body` once per iteration and sets the counter x_triangulation: the mean wall time of
/// an iteration over CGAL's Delaunay triangulation of the same field, timed in this run
/// (delaunay_floor.h), the floor of any Voronoi method.
template <class Body>
void timedAgainstTheFloor(benchmark::State& state, const ThreatField& f, Body body) {
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) body();
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() /
      static_cast<double>(std::max<benchmark::IterationCount>(state.iterations(), 1));
  state.counters["x_triangulation"] = ms / uav::bench::triangulationMs(f);
}

void BM_RoadmapWithEdgeCosts(benchmark::State& state) {
  const ThreatField& f = field(static_cast<int>(state.range(0)), layoutOf(state));
  PlannerParams params;
  params.k = 0.5;
  size_t edges = 0;
  timedAgainstTheFloor(state, f, [&] {
    Planner p(f, params);
    edges = p.roadmap().edges.size();
    benchmark::DoNotOptimize(p.roadmap().edges.size());
  });
  state.counters["edges"] = static_cast<double>(edges);
  state.counters["threats"] = static_cast<double>(f.threatCount());
}

/// The floor itself: CGAL's Delaunay triangulation of the field's threats.
void BM_DelaunayTriangulation(benchmark::State& state) {
  const ThreatField& f = field(static_cast<int>(state.range(0)), layoutOf(state));
  for (auto _ : state) benchmark::DoNotOptimize(uav::bench::triangulate(f));
}

/// A first plan with nothing built before: the planner (roadmap, index, sums, the edge costs
/// as `costing` says; for the refined method its corridor graph too) and one plan from `from`
/// to `to` (across the field: (200, 200) to (3800, 3800)). Counter edges_costed: the share of
/// the roadmap's edges costed by the plan's end.
void coldPlan(benchmark::State& state, Method method, uav::planner::EdgeCosting costing, Vec2 from,
              Vec2 to) {
  const ThreatField& f = field(static_cast<int>(state.range(0)), layoutOf(state));
  PlannerParams params;
  params.k = 0.5;
  params.method = method;
  params.edgeCosting = costing;
  uav::planner::Plan plan;
  double costed = 0.0;
  timedAgainstTheFloor(state, f, [&] {
    Planner p(f, params);
    plan = p.plan({from, to, NAN});
    costed = double(p.costedEdgeCount()) / double(std::max<size_t>(p.roadmap().edges.size(), 1));
    benchmark::DoNotOptimize(plan.path.size());
  });
  state.counters["found"] = plan.found() ? 1.0 : 0.0;
  state.counters["edges_costed"] = costed;
}

void BM_ColdPlan(benchmark::State& state, Method method, uav::planner::EdgeCosting costing) {
  coldPlan(state, method, costing, {200.0, 200.0}, {3800.0, 3800.0});
}

/// The roadmap's vertex nearest p outside every kill zone (a vertex is as far from its three
/// threats as it can be, but kill circles that overlap may still cover it).
Vec2 roadmapVertexNear(const Planner& p, const Vec2& at) {
  Vec2 best = at;
  double bestSq = INFINITY;
  for (const Vec2& v : p.roadmap().nodes) {
    if ((v - at).squaredNorm() < bestSq && !p.field().inKillZone(v)) {
      best = v;
      bestSq = (v - at).squaredNorm();
    }
  }
  return best;
}

/// A leg of about 566 km in the middle of the 4000 km field, between the roadmap's vertices
/// nearest (1800, 1800) and (2200, 2200): a mission in one part of a large threat picture.
void BM_ColdPlanLocal(benchmark::State& state, uav::planner::EdgeCosting costing) {
  const Planner& built = planner(static_cast<int>(state.range(0)), layoutOf(state));
  coldPlan(state, Method::Paper, costing, roadmapVertexNear(built, {1800.0, 1800.0}),
           roadmapVertexNear(built, {2200.0, 2200.0}));
}

/// Where the UAV is once it has flown `share` of the plan's path.
Vec2 alongPath(const uav::planner::Polyline& path, double share) {
  double total = 0.0;
  for (size_t i = 1; i < path.size(); ++i) total += (path[i] - path[i - 1]).norm();
  double left = share * total;
  for (size_t i = 1; i < path.size(); ++i) {
    const double step = (path[i] - path[i - 1]).norm();
    if (step >= left && step > 0.0) return path[i - 1] + (left / step) * (path[i] - path[i - 1]);
    left -= step;
  }
  return path.back();
}

void BM_Plan(benchmark::State& state, Method method) {
  const int radars = static_cast<int>(state.range(0));
  const Planner& p = method == Method::Refined ? plannerWithCorridors(radars, layoutOf(state))
                                               : planner(radars, layoutOf(state));
  uav::planner::Plan plan;
  for (auto _ : state) {
    plan = p.plan(method, {{200.0, 200.0}, {3800.0, 3800.0}, NAN});
    benchmark::DoNotOptimize(plan.path.size());  // an rvalue: see docs/comparison.md, notes
  }
  state.counters["found"] = plan.found() ? 1.0 : 0.0;
  state.counters["J"] = plan.total;
}

void BM_ReplanAfterTargetMove(benchmark::State& state, Method method) {
  const int radars = static_cast<int>(state.range(0));
  const Planner& p = method == Method::Refined ? plannerWithCorridors(radars, layoutOf(state))
                                               : planner(radars, layoutOf(state));
  // The UAV has flown a fifth of its first plan; the target moves 150 km and it plans again
  // from where it is, with its heading (the roadmap is kept: only the plan is redone).
  const uav::planner::Plan first = p.plan(method, {{200.0, 200.0}, {3800.0, 3800.0}, NAN});
  const Vec2 at = alongPath(first.path, 0.2), ahead = alongPath(first.path, 0.21);
  const double heading = std::atan2(ahead.y() - at.y(), ahead.x() - at.x());
  uav::planner::Plan plan;
  for (auto _ : state) {
    plan = p.plan(method, {at, {3800.0, 3650.0}, heading});
    benchmark::DoNotOptimize(plan.path.size());
  }
  state.counters["found"] = plan.found() ? 1.0 : 0.0;
}

/// A planner of its own for the pop-up benchmarks (they change it), built outside the timing,
/// and changed once outside it too: the first change in place also builds the tables changes
/// work on (VoronoiUpdater, at the first change, not with the roadmap), which the benchmark
/// states apart (docs/performance.md) rather than spread over its iterations.
Planner& changingPlanner(int radars, FieldLayout layout) {
  static std::map<std::pair<int, FieldLayout>, std::unique_ptr<Planner>> cache;
  auto& p = cache[{radars, layout}];
  if (!p) {
    p = std::make_unique<Planner>(field(radars, layout), PlannerParams{});
    uav::planner::ThreatChange warm;
    warm.kind = uav::planner::ThreatChange::Kind::AddRadar;
    warm.radar.id = "WARM";
    warm.radar.position = {2000.0, 2000.0};
    warm.radar.killRadius = 40.0 * std::sqrt(1000.0 / radars);
    warm.radar.gain = 1.0e10 * std::pow(warm.radar.killRadius / 120.0, 4);
    p->apply({warm});
  }
  return *p;
}

/// A radar pops up (seeded positions over the field, the field's kill radius and gain): the
/// roadmap is changed in place at scale, rebuilt at 1,000 threats and below (Planner::apply);
/// with `replan`, the plan to the target follows. A fixed number of iterations, fewer than
/// Planner::kChangesBeforeRebuild, so that every one is a change in place.
void BM_PopUpRadar(benchmark::State& state, bool replan) {
  const int radars = static_cast<int>(state.range(0));
  Planner& p = changingPlanner(radars, layoutOf(state));
  const double mean = 40.0 * std::sqrt(1000.0 / radars);
  uint64_t draw = 0x9E3779B97F4A7C15ull * static_cast<uint64_t>(radars + replan);
  auto uniform = [&](double lo, double hi) {
    draw = draw * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * (static_cast<double>(draw >> 11) / 9007199254740992.0);
  };
  int updates = 0, rebuilds = 0;
  for (auto _ : state) {
    uav::planner::ThreatChange c;
    c.kind = uav::planner::ThreatChange::Kind::AddRadar;
    c.radar.id = "POP" + std::to_string(updates + rebuilds);
    c.radar.position = {uniform(600.0, 3400.0), uniform(600.0, 3400.0)};
    c.radar.killRadius = mean;
    c.radar.gain = 1.0e10 * std::pow(mean / 120.0, 4);
    const uav::planner::ThreatUpdate done = p.apply({c});
    updates += done.updates;
    rebuilds += done.rebuilds;
    if (replan) benchmark::DoNotOptimize(p.plan({{200.0, 200.0}, {3800.0, 3800.0}}).path.size());
  }
  state.counters["in_place"] = updates;
  state.counters["rebuilt"] = rebuilds;
}

void fieldSizes(benchmark::internal::Benchmark* b) {
  for (int layout : {0, 1}) {
    for (int n : {10, 100, 1000, 10000, 100000}) b->Args({n, layout});
  }
  b->ArgNames({"radars", "clustered"});
}

/// The refined method up to 10,000 radars: its corridor graph (power diagram, portals, arcs
/// costed by the threat density), built once per field outside the timing, takes about 6 s at
/// 10,000 and grows linearly (a minute at 100,000, which this bench leaves out).
void refinedFieldSizes(benchmark::internal::Benchmark* b) {
  for (int layout : {0, 1}) {
    for (int n : {10, 100, 1000, 10000}) b->Args({n, layout});
  }
  b->ArgNames({"radars", "clustered"});
}

BENCHMARK(BM_RoadmapWithEdgeCosts)->Apply(fieldSizes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DelaunayTriangulation)->Apply(fieldSizes)->Unit(benchmark::kMillisecond);
using uav::planner::EdgeCosting;
BENCHMARK_CAPTURE(BM_ColdPlan, paper, Method::Paper, EdgeCosting::AtBuild)
    ->Apply(fieldSizes)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ColdPlan, paper_when_reached, Method::Paper, EdgeCosting::WhenReached)
    ->Apply(fieldSizes)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ColdPlanLocal, at_build, EdgeCosting::AtBuild)
    ->Apply(fieldSizes)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ColdPlanLocal, when_reached, EdgeCosting::WhenReached)
    ->Apply(fieldSizes)
    ->Unit(benchmark::kMillisecond);
// As `uavsim plan --method refined` makes it: the roadmap's edges are costed when reached, and
// the refined method reaches none of them.
BENCHMARK_CAPTURE(BM_ColdPlan, refined, Method::Refined, EdgeCosting::WhenReached)
    ->Apply(refinedFieldSizes)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plan, paper, Method::Paper)->Apply(fieldSizes)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plan, refined, Method::Refined)
    ->Apply(refinedFieldSizes)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReplanAfterTargetMove, paper, Method::Paper)
    ->Apply(fieldSizes)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReplanAfterTargetMove, refined, Method::Refined)
    ->Apply(refinedFieldSizes)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PopUpRadar, update, false)
    ->Apply(fieldSizes)
    ->Iterations(30)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PopUpRadar, update_and_replan, true)
    ->Apply(fieldSizes)
    ->Iterations(30)
    ->Unit(benchmark::kMillisecond);

}  // namespace

namespace {
// The parts of the roadmap build, to see where its time goes.
void BM_VoronoiDiagramOnly(benchmark::State& state) {
  const ThreatField& f = field(static_cast<int>(state.range(0)), layoutOf(state));
  for (auto _ : state) {
    auto map = uav::planner::VoronoiRoadmap::build(f);
    benchmark::DoNotOptimize(map.edges.size());
  }
}
void BM_ThreatIndexOnly(benchmark::State& state) {
  const ThreatField& f = field(static_cast<int>(state.range(0)), layoutOf(state));
  for (auto _ : state) {
    uav::planner::ThreatIndex index(f, PlannerParams{}.apf.rho0);
    benchmark::DoNotOptimize(&index);
  }
}
void BM_ThreatSumsOnly(benchmark::State& state) {
  const ThreatField& f = field(static_cast<int>(state.range(0)), layoutOf(state));
  for (auto _ : state) {
    uav::planner::ThreatSums sums(f);
    benchmark::DoNotOptimize(sums.radar({1000.0, 1000.0}));
  }
}
/// The edge costs alone (the roadmap, the sums and the index built before, outside the timing),
/// on one thread: what the build spends after the sums and the Voronoi diagram, times the cores.
void BM_EdgeCostsOnly(benchmark::State& state) {
  const Planner& p = planner(static_cast<int>(state.range(0)), layoutOf(state));
  const uav::planner::VoronoiRoadmap& map = p.roadmap();
  for (auto _ : state) {
    double sum = 0.0;
    for (const uav::planner::RoadmapEdge& e : map.edges) {
      const uav::planner::CostParts c = uav::planner::segmentCost(p.threatSums(), p.threatIndex(),
                                                                  map.edgeStart(e), map.edgeEnd(e));
      sum += c.radar + c.sam;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.counters["edges"] = static_cast<double>(map.edges.size());
}
/// Loading and validating a scale scenario from its text (the file read itself excluded: it is
/// the disk's, not uavsim's), as `uavsim validate` and every command do.
void BM_LoadScenario(benchmark::State& state) {
  const std::string text =
      uav::bench::scaleScenarioJson(static_cast<int>(state.range(0)), state.range(1) != 0).dump();
  size_t threats = 0;
  for (auto _ : state) {
    const uav::sim::Scenario sc = uav::sim::parseScenario(text, "scale.json");
    threats = sc.threats.threatCount();
    benchmark::DoNotOptimize(sc.threats.radars.size());
  }
  state.counters["threats"] = static_cast<double>(threats);
  state.counters["MB"] = static_cast<double>(text.size()) / 1e6;
}
BENCHMARK(BM_LoadScenario)->Apply(fieldSizes)->Unit(benchmark::kMillisecond);

/// A 1024 x 1024 mission figure (the scene built from the world, then rendered and read back),
/// without and with the heat layer, on the density goldens' missions (tests/figure/
/// scale_fixture.h: one target that moves, flown to the end outside the timing).
void BM_Frame(benchmark::State& state, bool heat) {
  static std::map<int, std::unique_ptr<uav::sim::World>> worlds;
  const int radars = static_cast<int>(state.range(0));
  auto& w = worlds[radars];
  if (!w) w = std::make_unique<uav::sim::World>(uav::testing::finishedScaleWorld(radars, 7));
  static uav::render::FigureRenderer renderer(1024, 1024);
  uav::figure::FigureOptions options;
  options.hud = false;
  options.widthPx = options.heightPx = 1024;
  if (heat) options.shown = {uav::figure::Layer::Heat};
  for (auto _ : state) {
    const uav::render::Image image = renderer.render(uav::figure::missionScene(*w, options));
    benchmark::DoNotOptimize(image.rgb.size());
  }
}
void uniformFieldSizes(benchmark::internal::Benchmark* b) {
  for (int n : {10, 100, 1000, 10000, 100000}) b->Args({n, 0});
  b->ArgNames({"radars", "clustered"});
}
BENCHMARK_CAPTURE(BM_Frame, plain, false)->Apply(uniformFieldSizes)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Frame, heat, true)->Apply(uniformFieldSizes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VoronoiDiagramOnly)->Apply(fieldSizes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ThreatIndexOnly)->Apply(fieldSizes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ThreatSumsOnly)->Apply(fieldSizes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EdgeCostsOnly)->Apply(fieldSizes)->Unit(benchmark::kMillisecond);
}  // namespace
BENCHMARK_MAIN();

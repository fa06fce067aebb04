// The paper's claim, measured: the Voronoi roadmap planner against grid A* and OMPL's sampling
// planners on the same problems, every path judged by one cost yardstick. docs/comparison.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "compare/evaluate.h"
#include "compare/fields.h"
#include "planner/grid_search.h"
#include "planner/ompl_search.h"
#include "planner/planner.h"
#include "sim/scenario.h"

namespace {

using uav::compare::PathMetrics;
using uav::compare::Problem;
using uav::planner::Planner;

// kDoNotOptimizeNote: Google Benchmark 1.7.1's DoNotOptimize(T&) on a double that is read
// afterwards can leave garbage in it with GCC (its "+m,r" asm constraint: google/benchmark#903,
// GCC PR 92597); it did here (J_own came out as 4.6e-310). Only rvalues, which take the
// input-only overload, are passed to it.

/// One problem with its planner built once: the yardstick's piece length and the reference J.
struct Case {
  Problem problem;
  std::unique_ptr<Planner> planner;
  double pieceLength = 0.0;
  double voronoiJ = 0.0;  // common-yardstick J of the uavsim plan, for the J_vs_voronoi ratio
};

std::vector<Case>& cases() {
  static std::vector<Case> all = [] {
    std::vector<Problem> problems;
    const uav::sim::Scenario sc =
        uav::sim::loadScenario(UAVSIM_SOURCE_DIR "/scenarios/paper-fig4.json");
    for (size_t t = 0; t < sc.targets.size(); ++t) {
      problems.push_back({"paper-" + sc.targets[t].id, sc.threats, sc.planner, sc.uav.start,
                          sc.targets[t].position});
    }
    for (uint64_t seed : {1, 2, 3}) problems.push_back(uav::compare::randomProblem(seed, 24, 6));
    problems.push_back(uav::compare::randomProblem(4, 96, 24));  // four times as dense
    problems.back().name = "dense4";
    std::vector<Case> out;
    for (Problem& p : problems) {
      Case c;
      c.planner = std::make_unique<Planner>(p.field, p.params);
      c.pieceLength = c.planner->costPieceLength();
      const auto plan = c.planner->plan(p.start, p.goal);
      c.voronoiJ =
          uav::compare::evaluatePath(p.field, plan.path, p.start, p.goal, c.pieceLength, p.params.k)
              .J;
      c.problem = std::move(p);
      out.push_back(std::move(c));
    }
    return out;
  }();
  return all;
}

PathMetrics evaluate(const Case& c, const uav::planner::Polyline& path) {
  return uav::compare::evaluatePath(c.problem.field, path, c.problem.start, c.problem.goal,
                                    c.pieceLength, c.problem.params.k);
}

void report(benchmark::State& state, const Case& c, const PathMetrics& m, double ownJ,
            double searchNodes) {
  state.counters["found"] = m.found ? 1 : 0;
  state.counters["J"] = m.found ? m.J : 0;
  state.counters["J_vs_vor"] = m.found ? m.J / c.voronoiJ : 0;
  state.counters["J_fine"] = m.found ? m.Jfine : 0;
  state.counters["J_own"] = m.found ? ownJ : 0;
  state.counters["len_km"] = m.length;
  state.counters["margin_km"] = m.margin;
  state.counters["search"] = searchNodes;
}

void BM_VoronoiPlan(benchmark::State& state, const Case* c) {
  uav::planner::Plan plan;
  for (auto _ : state) {
    plan = c->planner->plan(c->problem.start, c->problem.goal);
    benchmark::DoNotOptimize(plan.path.size());  // an rvalue: see kDoNotOptimizeNote
  }
  report(state, *c, evaluate(*c, plan.path), plan.total,
         static_cast<double>(c->planner->roadmap().nodes.size()));
  state.counters["edges"] = static_cast<double>(c->planner->roadmap().edges.size());
}

void BM_VoronoiBuildAndPlan(benchmark::State& state, const Case* c) {
  uav::planner::Plan plan;
  size_t nodes = 0;
  for (auto _ : state) {
    const Planner p(c->problem.field, c->problem.params);
    plan = p.plan(c->problem.start, c->problem.goal);
    nodes = p.roadmap().nodes.size();
    benchmark::DoNotOptimize(plan.path.size());  // an rvalue: see kDoNotOptimizeNote
  }
  report(state, *c, evaluate(*c, plan.path), plan.total, static_cast<double>(nodes));
}

void BM_GridAStar(benchmark::State& state, const Case* c, double cellKm) {
  uav::planner::GridResult r;
  const uav::planner::GridOptions options{cellKm, c->pieceLength, true};
  for (auto _ : state) {
    r = uav::planner::planGrid(c->problem.field, c->problem.start, c->problem.goal,
                               c->problem.params.k, options);
    benchmark::DoNotOptimize(r.path.size());
  }
  report(state, *c, evaluate(*c, r.path), r.total, static_cast<double>(r.expanded));
  state.counters["cells"] = static_cast<double>(r.cells);
}

void BM_Ompl(benchmark::State& state, const Case* c, uav::planner::OmplAlgorithm algorithm,
             double budget) {
  const uav::planner::OmplOptions options{algorithm, budget, c->pieceLength};
  int runs = 0, found = 0, withFirst = 0;
  double sumJ = 0, sumFine = 0, sumOwn = 0, sumLen = 0, sumFirst = 0, sumFirstJ = 0,
         sumVertices = 0;
  double bestJ = INFINITY, worstJ = 0, minMargin = INFINITY;
  for (auto _ : state) {
    const uav::planner::OmplResult r = uav::planner::planOmpl(
        c->problem.field, c->problem.start, c->problem.goal, c->problem.params.k, options);
    state.SetIterationTime(r.seconds);
    ++runs;
    sumVertices += static_cast<double>(r.vertices);
    const PathMetrics m = evaluate(*c, r.path);
    if (!(r.found && m.found)) continue;
    ++found;
    sumJ += m.J;
    sumFine += m.Jfine;
    sumOwn += r.total;
    sumLen += m.length;
    bestJ = std::min(bestJ, m.J);
    worstJ = std::max(worstJ, m.J);
    minMargin = std::min(minMargin, m.margin);
    if (!std::isnan(r.firstSolution)) {
      ++withFirst;
      sumFirst += r.firstSolution;
      sumFirstJ += r.firstTotal;
    }
  }
  // Means over the runs that found a path; found is the fraction of runs that did.
  state.counters["found"] = runs > 0 ? static_cast<double>(found) / runs : 0;
  state.counters["J"] = found > 0 ? sumJ / found : 0;
  state.counters["J_vs_vor"] = found > 0 ? sumJ / found / c->voronoiJ : 0;
  state.counters["J_best"] = found > 0 ? bestJ : 0;
  state.counters["J_worst"] = found > 0 ? worstJ : 0;
  state.counters["J_fine"] = found > 0 ? sumFine / found : 0;
  state.counters["J_own"] = found > 0 ? sumOwn / found : 0;
  state.counters["len_km"] = found > 0 ? sumLen / found : 0;
  state.counters["margin_km"] = found > 0 ? minMargin : 0;  // the smallest over the runs
  state.counters["search"] = runs > 0 ? sumVertices / runs : 0;
  if (withFirst > 0) {  // PRM* reports no intermediate solutions
    state.counters["t_first_ms"] = 1e3 * sumFirst / withFirst;
    state.counters["J_own_first"] = sumFirstJ / withFirst;  // own J of the first solution
  }
}

}  // namespace

int main(int argc, char** argv) {
  uav::planner::initOmpl(42);
  for (const Case& c : cases()) {
    const std::string& n = c.problem.name;
    benchmark::RegisterBenchmark(("Voronoi_plan/" + n).c_str(), BM_VoronoiPlan, &c)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("Voronoi_build+plan/" + n).c_str(), BM_VoronoiBuildAndPlan, &c)
        ->Unit(benchmark::kMillisecond);
    for (double cell : {50.0, 20.0, 10.0}) {
      benchmark::RegisterBenchmark(
          ("Grid_A*/" + std::to_string(static_cast<int>(cell)) + "km/" + n).c_str(), BM_GridAStar,
          &c, cell)
          ->Unit(benchmark::kMillisecond);
    }
    using uav::planner::OmplAlgorithm;
    const struct {
      OmplAlgorithm algorithm;
      double budget;
      int iterations;
    } runs[] = {{OmplAlgorithm::RRTstar, 0.01, 20}, {OmplAlgorithm::RRTstar, 0.05, 20},
                {OmplAlgorithm::RRTstar, 0.2, 10},  {OmplAlgorithm::RRTstar, 1.0, 5},
                {OmplAlgorithm::PRMstar, 1.0, 5},   {OmplAlgorithm::BITstar, 1.0, 5}};
    for (const auto& r : runs) {
      char name[96];
      std::snprintf(name, sizeof name, "%s/%gs/%s", uav::planner::toString(r.algorithm), r.budget,
                    n.c_str());
      benchmark::RegisterBenchmark(name, BM_Ompl, &c, r.algorithm, r.budget)
          ->UseManualTime()
          ->Iterations(r.iterations)
          ->Unit(benchmark::kMillisecond);
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

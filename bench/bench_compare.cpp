// Every planning method against the baselines on one yardstick (J_fine): the paper scenario's
// three legs, three random fields and a dense one, and 20 fields of 10 to 1,000 radars, each at
// k = 0, 0.5 and 1. docs/comparison.md has the command, the tables and what they say.
//
// Google Benchmark times each method; the side file (--results=FILE, JSON) keeps what the
// tables need beyond its counters: every OMPL run's J_fine and the J_fine of each solution an
// anytime planner improved to, with its time, so that the time a baseline takes to reach the
// refined plan's J can be read off.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "compare/evaluate.h"
#include "compare/fields.h"
#include "planner/corridor/corridor_graph.h"
#include "planner/fine_cost.h"
#include "planner/methods/baseline/grid_search.h"
#include "planner/methods/baseline/ompl_search.h"
#include "planner/planner.h"
#include "scenario/scenario.h"

namespace {

using uav::compare::PathMetrics;
using uav::compare::Problem;
using uav::planner::Method;
using uav::planner::Planner;
using Clock = std::chrono::steady_clock;

// kDoNotOptimizeNote: Google Benchmark 1.7.1's DoNotOptimize(T&) on a double that is read
// afterwards can leave garbage in it with GCC (its "+m,r" asm constraint: google/benchmark#903,
// GCC PR 92597). Only rvalues, which take the input-only overload, are passed to it.

/// One problem at one k, with its planner (roadmap and corridor graph) built once.
struct Case {
  Problem problem;
  double k = 0.5;
  std::string kind;  ///< paper, random, dense, field (for the report's panels)
  std::unique_ptr<Planner> planner;
  std::string name() const {
    char k_[16];
    std::snprintf(k_, sizeof k_, "k%g", k);
    return problem.name + "/" + k_;
  }
};

std::vector<Case>& cases() {
  static std::vector<Case> all = [] {
    std::vector<std::pair<Problem, std::string>> problems;
    const uav::sim::Scenario sc =
        uav::sim::loadScenario(UAVSIM_SOURCE_DIR "/scenarios/paper-fig4.json");
    for (const uav::sim::TargetSpec& t : sc.targets)
      problems.push_back(
          {{"paper-" + t.id, sc.threats, sc.planner, sc.uav.start, t.position}, "paper"});
    for (uint64_t seed : {1, 2, 3})
      problems.push_back({uav::compare::randomProblem(seed, 24, 6), "random"});
    problems.push_back({uav::compare::randomProblem(4, 96, 24), "dense"});  // four times as dense
    problems.back().first.name = "dense4";
    uint64_t seed = 100;
    for (int n : uav::compare::densityCounts())
      problems.push_back({uav::compare::densityProblem(seed++, n), "field"});
    std::vector<Case> out;
    for (const auto& [p, kind] : problems) {
      for (double k : {0.0, 0.5, 1.0}) {
        Case c;
        c.problem = p;
        c.problem.params.k = k;
        c.k = k;
        c.kind = kind;
        c.planner = std::make_unique<Planner>(c.problem.field, c.problem.params);
        c.planner->corridors();  // built once, outside every timing
        out.push_back(std::move(c));
      }
    }
    return out;
  }();
  return all;
}

/// One entry per (problem, k, method, budget): Google Benchmark may call a function more than
/// once (a first run to size the iterations), and the last call's runs are the ones kept.
std::map<std::string, nlohmann::json>& results() {
  static std::map<std::string, nlohmann::json> all;
  return all;
}

PathMetrics evaluate(const Case& c, const uav::planner::Polyline& path) {
  return uav::compare::evaluatePath(c.problem.field, path, c.problem.start, c.problem.goal,
                                    c.planner->costPieceLength(), c.k);
}

double fineJ(const Case& c, const uav::planner::Polyline& path) {
  return uav::planner::fineCost(c.problem.field, path, c.planner->costPieceLength()).weighted(c.k);
}

void record(const Case& c, const std::string& method, double budget, nlohmann::json runs) {
  char budget_[32];
  std::snprintf(budget_, sizeof budget_, "%g", budget);
  results()[c.name() + "/" + method + "/" + budget_] =
      nlohmann::json{{"problem", c.problem.name},
                     {"kind", c.kind},
                     {"radars", c.problem.field.radars.size()},
                     {"sams", c.problem.field.sams.size()},
                     {"k", c.k},
                     {"method", method},
                     {"budget_s", budget},
                     {"runs", std::move(runs)}};
}

nlohmann::json runJson(const PathMetrics& m, double seconds) {
  return {{"found", m.found},
          {"J_fine", m.found ? m.Jfine : 0.0},
          {"length_km", m.length},
          {"margin_km", m.margin},
          {"seconds", seconds}};
}

void counters(benchmark::State& state, const PathMetrics& m) {
  state.counters["found"] = m.found ? 1 : 0;
  state.counters["J_fine"] = m.found ? m.Jfine : 0;
  state.counters["len_km"] = m.length;
  state.counters["margin_km"] = m.margin;
}

/// A method of the uavsim planner (refined, paper), the roadmap and corridor graph built.
void BM_Method(benchmark::State& state, const Case* c, Method method) {
  uav::planner::Plan plan;
  double seconds = 0.0;
  size_t n = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    plan = c->planner->plan(method, {c->problem.start, c->problem.goal, NAN});
    seconds += std::chrono::duration<double>(Clock::now() - t0).count();
    ++n;
    benchmark::DoNotOptimize(plan.path.size());  // an rvalue: see kDoNotOptimizeNote
  }
  const PathMetrics m = evaluate(*c, plan.path);
  counters(state, m);
  record(*c, std::string(toString(method)), 0.0, nlohmann::json::array({runJson(m, seconds / n)}));
}

/// Building what the refined method searches: Voronoi roadmap and corridor graph.
void BM_RefinedBuild(benchmark::State& state, const Case* c) {
  size_t arcs = 0;
  for (auto _ : state) {
    const Planner p(c->problem.field, c->problem.params);
    arcs = p.corridors().arcCount();
    benchmark::DoNotOptimize(arcs + 0);  // an rvalue: see kDoNotOptimizeNote
  }
  state.counters["arcs"] = static_cast<double>(arcs);
}

void BM_Grid(benchmark::State& state, const Case* c, double cellKm) {
  uav::planner::GridResult r;
  double seconds = 0.0;
  size_t n = 0;
  const uav::planner::GridOptions options{cellKm, c->planner->costPieceLength(), true};
  for (auto _ : state) {
    const auto t0 = Clock::now();
    r = uav::planner::planGrid(c->problem.field, c->problem.start, c->problem.goal, c->k, options);
    seconds += std::chrono::duration<double>(Clock::now() - t0).count();
    ++n;
    benchmark::DoNotOptimize(r.path.size());
  }
  const PathMetrics m = evaluate(*c, r.path);
  counters(state, m);
  state.counters["expanded"] = static_cast<double>(r.expanded);
  record(*c, "grid" + std::to_string(static_cast<int>(cellKm)), 0.0,
         nlohmann::json::array({runJson(m, seconds / n)}));
}

/// An OMPL planner run `iterations` times at a time budget; every run kept in the side file, with
/// the J_fine of each improvement of the anytime planners.
void BM_Ompl(benchmark::State& state, const Case* c, uav::planner::OmplAlgorithm algorithm,
             double budget) {
  uav::planner::OmplOptions options;
  options.algorithm = algorithm;
  options.timeBudget = budget;
  options.samPieceKm = c->planner->costPieceLength();
  options.recordImprovements = algorithm != uav::planner::OmplAlgorithm::PRMstar;
  nlohmann::json runs = nlohmann::json::array();
  double sum = 0.0;
  int found = 0;
  for (auto _ : state) {
    const uav::planner::OmplResult r =
        uav::planner::planOmpl(c->problem.field, c->problem.start, c->problem.goal, c->k, options);
    state.SetIterationTime(r.seconds);
    const PathMetrics m = evaluate(*c, r.path);
    nlohmann::json run = runJson(m, r.seconds);
    run["vertices"] = r.vertices;
    nlohmann::json curve = nlohmann::json::array();
    for (const auto& [t, path] : r.improvements) curve.push_back({t, fineJ(*c, path)});
    run["anytime"] = curve;
    runs.push_back(std::move(run));
    if (r.found && m.found) {
      sum += m.Jfine;
      ++found;
    }
  }
  state.counters["found"] = static_cast<double>(found) / static_cast<double>(runs.size());
  state.counters["J_fine"] = found > 0 ? sum / found : 0.0;
  record(*c, uav::planner::toString(algorithm), budget, std::move(runs));
}

}  // namespace

int main(int argc, char** argv) {
  // --results=FILE: the side file (default bench_compare_results.json).
  std::string resultsFile = "bench_compare_results.json";
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--results=", 10) == 0) {
      resultsFile = argv[i] + 10;
    } else {
      args.push_back(argv[i]);
    }
  }
  int n = static_cast<int>(args.size());
  uav::planner::initOmpl(42);
  using uav::planner::OmplAlgorithm;
  for (const Case& c : cases()) {
    const std::string name = c.name();
    auto reg = [&](const std::string& what, auto&&... a) {
      return benchmark::RegisterBenchmark((what + "/" + name).c_str(), a...);
    };
    reg("Refined", BM_Method, &c, Method::Refined)->Unit(benchmark::kMillisecond);
    reg("Paper", BM_Method, &c, Method::Paper)->Unit(benchmark::kMillisecond);
    if (c.k == 0.5) reg("RefinedBuild", BM_RefinedBuild, &c)->Unit(benchmark::kMillisecond);
    for (double cell : {50.0, 20.0, 10.0}) {
      reg("Grid" + std::to_string(static_cast<int>(cell)) + "km", BM_Grid, &c, cell)
          ->Unit(benchmark::kMillisecond)
          ->Iterations(1);
    }
    const struct {
      OmplAlgorithm algorithm;
      double budget;
      int runs;
    } ompl[] = {{OmplAlgorithm::RRTstar, 0.1, 3},
                {OmplAlgorithm::RRTstar, 1.0, 2},
                {OmplAlgorithm::RRTstar, 5.0, 2},
                {OmplAlgorithm::BITstar, 5.0, 2},
                {OmplAlgorithm::PRMstar, 5.0, 1}};
    for (const auto& o : ompl) {
      char what[64];
      std::snprintf(what, sizeof what, "%s/%gs", uav::planner::toString(o.algorithm), o.budget);
      reg(what, BM_Ompl, &c, o.algorithm, o.budget)
          ->UseManualTime()
          ->Iterations(o.runs)
          ->Unit(benchmark::kMillisecond);
    }
  }
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  nlohmann::json out = nlohmann::json::array();
  for (auto& [key, entry] : results()) out.push_back(std::move(entry));
  std::ofstream(resultsFile) << out.dump() << "\n";
  std::fprintf(stderr, "bench_compare: wrote %s (%zu entries)\n", resultsFile.c_str(),
               results().size());
  return 0;
}

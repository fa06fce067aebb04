// Campaign throughput (docs/performance.md, "Campaigns"): paper-sized missions (20 threats,
// 3 targets that move once, the paper's method, no figures) run by `uavsim campaign`'s engine
// on 1 and 2 worker processes, in runs per minute. The issue's target: 2,000 a minute on 2 cores.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "campaign/campaign_plan.h"
#include "campaign/campaign_runner.h"

namespace {

namespace fs = std::filesystem;
using namespace uav::campaign;

/// The first `count` fields of campaigns/paper-sized.json's family, at one k.
CampaignPlan paperSized(int count) {
  const std::string text = R"({"name": "bench-paper-sized",
    "generate": {"family": "uniform", "seed": 4000, "count": )" +
                           std::to_string(count) + R"(,
                 "size_km": 4000, "radars": 16, "sams": 4, "targets": 3, "moves": 1,
                 "method": "paper"}})";
  return CampaignPlan(parseCampaign(text, UAVSIM_SOURCE_DIR "/campaigns/bench.json"));
}

void BM_CampaignPaperSized(benchmark::State& state) {
  const int jobs = int(state.range(0));
  const CampaignPlan plan = paperSized(200);
  const fs::path out = fs::temp_directory_path() / "uavsim-bench-campaign";
  size_t runs = 0;
  double seconds = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(out);
    state.ResumeTiming();
    CampaignOptions o;
    o.outDir = out.string();
    o.jobs = jobs;
    const CampaignTotals t = runCampaign(plan, o, [] { return 0; });
    seconds += t.seconds;
    if (t.done != plan.runs().size() || t.errors) state.SkipWithError("a run did not complete");
    runs += t.done;
  }
  fs::remove_all(out);
  // A plain number (Google Benchmark's rates are per second): runs a minute of wall time.
  state.counters["runs_per_min"] = 60.0 * double(runs) / seconds;
}
BENCHMARK(BM_CampaignPaperSized)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(2);

}  // namespace

BENCHMARK_MAIN();

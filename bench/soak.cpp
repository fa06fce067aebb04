// Soak: the paper mission N times in one process, as `uavsim run` does it (load, fly, write the
// record, render and encode the figure), with the resident memory after each run. Memory must be
// flat: a leak or a cache that grows shows as a slope. Results: docs/performance.md, "Soak".
//
//   build/soak [RUNS=1000] [--no-figures]
//
// Prints one line every 50 runs and a verdict; exits 1 if the resident set grew by more than
// 4 MB from run 50 to the last (the first runs fill the allocator's and Mesa's pools).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "figure/mission_scene.h"
#include "render/figure_renderer.h"
#include "render/png_writer.h"
#include "scenario/scenario.h"
#include "sim/summary.h"
#include "sim/world.h"

namespace {

double residentMb() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1048576.0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace uav;
  int runs = 1000;
  bool figures = true;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--no-figures") == 0)
      figures = false;
    else
      runs = std::atoi(argv[i]);
  }
  const std::string scenario = std::string(UAVSIM_SOURCE_DIR) + "/scenarios/paper-fig4.json";
  const std::string out = (std::filesystem::temp_directory_path() / "uavsim-soak").string();
  const auto t0 = std::chrono::steady_clock::now();
  double at50 = 0.0, peak = 0.0;
  std::string firstSummary;
  std::printf("%6s %10s %8s\n", "run", "rss_MB", "s");
  for (int run = 1; run <= runs; ++run) {
    sim::World world(sim::loadScenario(scenario));
    world.run();
    sim::writeRunOutputs(world, out);
    if (figures) {
      figure::FigureOptions fig;
      render::FigureRenderer renderer(1024, 1024);
      const std::vector<unsigned char> png =
          render::encodePng(renderer.render(figure::missionScene(world, fig)));
      if (png.empty()) return 2;
    }
    // Every run is the same run.
    const std::string summary = sim::summaryJson(world)["outcome"].dump() +
                                std::to_string(world.recording().stateHashes.back());
    if (run == 1) firstSummary = summary;
    if (summary != firstSummary) {
      std::printf("run %d differs from run 1\n", run);
      return 1;
    }
    const double rss = residentMb();
    peak = std::max(peak, rss);
    if (run == 50) at50 = rss;
    if (run == 1 || run % 50 == 0 || run == runs) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("%6d %10.1f %8.1f\n", run, rss, s);
      std::fflush(stdout);
    }
  }
  std::filesystem::remove_all(out);
  const double growth = residentMb() - at50;
  std::printf("resident set: %.1f MB after run 50, %.1f MB after run %d (%+.1f MB), peak %.1f MB\n",
              at50, residentMb(), runs, growth, peak);
  if (runs > 50 && growth > 4.0) {
    std::printf("NOT FLAT: grew by %.1f MB\n", growth);
    return 1;
  }
  std::printf("flat\n");
  return 0;
}

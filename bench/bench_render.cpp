// Frames per second of the headless renderer on a 1024x1024 figure: ~25 kill zones, ~100
// roadmap edges, three tracks of up to 4000 points; render only, render + PNG (sync), and
// render + PNG on AsyncPngWriter's worker threads.
//   ./build/bench_render [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "render/async_png_writer.h"
#include "render/figure_renderer.h"
#include "render/png_writer.h"
#include "render/synthetic_scene.h"

namespace {

using namespace uav::render;

constexpr int kSize = 1024;

FigureRenderer& renderer() {
  static FigureRenderer instance(kSize, kSize);
  return instance;
}

Scene benchScene(bool hud) {
  SyntheticSceneSpec spec;
  spec.circles = 25;
  spec.edges = 100;
  spec.trackPoints = 4000;
  spec.hud = hud;
  return syntheticFigureScene(spec);
}

std::filesystem::path outDir() {
  const auto dir = std::filesystem::temp_directory_path() / "uavsim_bench_render";
  std::filesystem::create_directories(dir);
  return dir;
}

void setFps(benchmark::State& state) {
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_Render(benchmark::State& state) {
  const Scene scene = benchScene(state.range(0) != 0);
  for (auto _ : state) {
    Image image = renderer().render(scene);
    benchmark::DoNotOptimize(image.rgb.data());
  }
  setFps(state);
}
BENCHMARK(BM_Render)->ArgName("hud")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_EncodePngOnly(benchmark::State& state) {
  const Image image = renderer().render(benchScene(false));
  for (auto _ : state) {
    auto bytes = encodePng(image);
    benchmark::DoNotOptimize(bytes.data());
  }
  setFps(state);
}
BENCHMARK(BM_EncodePngOnly)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RenderWritePngSync(benchmark::State& state) {
  const Scene scene = benchScene(false);
  const std::string path = (outDir() / "sync.png").string();
  for (auto _ : state) {
    writePng(path, renderer().render(scene));  // throws io::OutputError: the run stops
  }
  setFps(state);
}
BENCHMARK(BM_RenderWritePngSync)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RenderWritePngAsync(benchmark::State& state) {
  const Scene scene = benchScene(false);
  const auto dir = outDir();
  AsyncPngWriter writer(static_cast<int>(state.range(0)), 4);
  int frame = 0;
  for (auto _ : state) {
    // A few file names reused, so the benchmark does not fill the disk.
    writer.submit((dir / ("async_" + std::to_string(frame++ % 8) + ".png")).string(),
                  renderer().render(scene));
  }
  const PngWriteStatus status = writer.finish();  // the tail of the queue counts too
  if (!status.ok) state.SkipWithError(status.firstError.c_str());
  setFps(state);
}
BENCHMARK(BM_RenderWritePngAsync)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();

// Not a test: the mission figure across a seeded scale field (tests/figure/scale_fixture.h),
// written to PNGs for looking at, with the time each part takes (the frame times in
// docs/rendering.md, "Dense fields"):
//   density_demo OUT_DIR [RADARS [SIZE [SEED]]]
// Writes OUT_DIR/uniform-RADARS-SIZE.png and OUT_DIR/uniform-RADARS-SIZE-heat.png. With
// DENSITY_DEMO_BREAKDOWN set, also the frame without each kind of item.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "figure/mission_scene.h"
#include "render/figure_renderer.h"
#include "render/png_writer.h"
#include "scale_fixture.h"

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void breakdown(uav::render::FigureRenderer& renderer, const uav::render::Scene& full) {
  auto timeOf = [&](const uav::render::Scene& scene) {
    std::vector<double> ms;
    for (int rep = 0; rep < 3; ++rep) {
      const auto t = Clock::now();
      (void)renderer.render(scene);
      ms.push_back(msSince(t));
    }
    return median(ms);
  };
  uav::render::Scene cut = full;
  cut.polylines.clear();
  cut.segmentSets.clear();
  size_t segments = 0;
  for (const auto& set : full.segmentSets) segments += set.endsKm.size() / 2;
  std::printf("  without its %zu polylines and %zu edges in sets: %.1f ms\n", full.polylines.size(),
              segments, timeOf(cut));
  cut = full;
  cut.discUnions.clear();
  std::printf("  without disc unions: %.1f ms\n", timeOf(cut));
  cut = full;
  cut.heat.reset();
  std::printf("  without heat: %.1f ms\n", timeOf(cut));
  cut = full;
  cut.polylines.clear();
  cut.segmentSets.clear();
  cut.discUnions.clear();
  cut.circles.clear();
  cut.markers.clear();
  cut.labels.clear();
  cut.heat.reset();
  std::printf("  frame, legend and title only: %.1f ms\n", timeOf(cut));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR [RADARS [SIZE [SEED]]]\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  const int radars = argc > 2 ? std::atoi(argv[2]) : 100000;
  const int size = argc > 3 ? std::atoi(argv[3]) : 1024;
  const uint64_t seed = argc > 4 ? std::strtoull(argv[4], nullptr, 10) : 7;
  try {
    auto t0 = Clock::now();
    const uav::sim::World world = uav::testing::finishedScaleWorld(radars, seed);
    std::printf("%d radars: mission run in %.0f ms\n", radars, msSince(t0));
    uav::render::FigureRenderer renderer(size, size);
    for (bool heat : {false, true}) {
      const std::function<uav::render::Scene()> makeScene = [&]() {
        uav::figure::FigureOptions options;
        options.hud = false;
        options.widthPx = options.heightPx = size;
        if (heat) options.shown = {uav::figure::Layer::Heat};
        return uav::figure::missionScene(world, options);
      };
      std::vector<double> sceneMs, renderMs;
      uav::render::Image image;
      for (int rep = 0; rep < 5; ++rep) {
        t0 = Clock::now();
        const uav::render::Scene scene = makeScene();
        sceneMs.push_back(msSince(t0));
        t0 = Clock::now();
        image = renderer.render(scene);
        renderMs.push_back(msSince(t0));
      }
      const double s = median(sceneMs), r = median(renderMs);
      std::printf("%dx%d%s: scene %.1f ms + render %.1f ms = %.1f ms (medians of 5)\n", size, size,
                  heat ? " with heat" : "", s, r, s + r);
      if (std::getenv("DENSITY_DEMO_BREAKDOWN") != nullptr) breakdown(renderer, makeScene());
      const std::string path = dir + "/uniform-" + std::to_string(radars) + "-" +
                               std::to_string(size) + (heat ? "-heat" : "") + ".png";
      uav::render::writePng(path, image);  // io::OutputError: reported below
      std::printf("wrote %s\n", path.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "density_demo: %s\n", e.what());
    return 1;
  }
  return 0;
}

// Golden images of the synthetic paper-like figure at 512x512, with and without HUD.
// Goldens: tests/golden/render/*.png; see tests/golden/README.md for how to update them.
#include <gtest/gtest.h>

#include "render/figure_renderer.h"
#include "render/golden.h"
#include "render/image_compare.h"
#include "render/synthetic_scene.h"

namespace uav::render {
namespace {

constexpr int kSize = 512;

// One renderer for the whole suite: creating the context and font atlas is the slow part.
FigureRenderer& renderer() {
  static FigureRenderer instance(kSize, kSize);
  return instance;
}

Scene figure(bool hud) {
  SyntheticSceneSpec spec;
  spec.hud = hud;
  return syntheticFigureScene(spec);
}

TEST(GoldenRender, FigureWithoutHud) {
  testing::expectMatchesGolden(renderer().render(figure(false)), "render/figure_512.png");
}

TEST(GoldenRender, FigureWithHud) {
  testing::expectMatchesGolden(renderer().render(figure(true)), "render/figure_hud_512.png");
}

// The comparison must notice a real change: without the replanned (red) track the figure has
// to fail against the golden.
TEST(GoldenRender, RemovingAPolylineFailsTheComparison) {
  Scene scene = figure(false);
  const auto red =
      std::find_if(scene.polylines.begin(), scene.polylines.end(),
                   [](const Polyline& p) { return p.color == palette::replannedTrack; });
  ASSERT_NE(red, scene.polylines.end());
  scene.polylines.erase(red);
  const ImageComparison result =
      testing::compareWithGolden(renderer().render(scene), "render/figure_512.png");
  ASSERT_TRUE(result.sameSize) << "golden render/figure_512.png missing";
  const testing::GoldenTolerance tolerance;
  EXPECT_FALSE(result.within(tolerance.maxBadFraction, tolerance.maxRms)) << result.summary();
  EXPECT_GT(result.badFraction, tolerance.maxBadFraction) << result.summary();
}

}  // namespace
}  // namespace uav::render

// Golden images of dense figures (512x512, no HUD): the missions across a 1,000-threat and a
// 100,000-threat field, each without and with the heat layer; and the checks that a dense figure
// reads like a paper figure: white ground, the field not painted solid.
#include <gtest/gtest.h>

#include <cstdio>

#include "figure/mission_scene.h"
#include "render/figure_renderer.h"
#include "render/golden.h"
#include "scale_fixture.h"

namespace uav::figure {
namespace {

constexpr int kSize = 512;

render::FigureRenderer& renderer() {
  static render::FigureRenderer r(kSize, kSize);
  return r;
}

const sim::World& mission1000() {
  static const sim::World w = testing::finishedScaleWorld(1000, 7);
  return w;
}

render::Scene missionFigure(const sim::World& w, bool heat) {
  FigureOptions o;
  o.hud = false;
  o.widthPx = o.heightPx = kSize;
  if (heat) o.shown = {Layer::Heat};
  return missionScene(w, o);
}

/// Share of the plot's pixels darker than mid-grey, and their mean lightness (0..1).
struct Ink {
  double darkShare = 0.0, meanLightness = 0.0;
};
Ink inkOf(const render::Image& image, const render::PixelRect& plot) {
  Ink ink;
  size_t n = 0;
  for (int y = static_cast<int>(plot.y0) + 1; y < static_cast<int>(plot.y1) - 1; ++y) {
    for (int x = static_cast<int>(plot.x0) + 1; x < static_cast<int>(plot.x1) - 1; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      const double l = (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0;
      ink.darkShare += l < 0.5 ? 1.0 : 0.0;
      ink.meanLightness += l;
      ++n;
    }
  }
  ink.darkShare /= static_cast<double>(n);
  ink.meanLightness /= static_cast<double>(n);
  return ink;
}

TEST(GoldenDensity, Uniform1000Mission) {
  const render::Scene scene = missionFigure(mission1000(), false);
  const render::Image image = renderer().render(scene);
  testing::expectMatchesGolden(image, "figure/uniform-1000-mission.png");
  // Scaled-down markers, one layer of kill zones, a few labels: mostly white ground.
  const Ink ink = inkOf(image, renderer().layoutFor(scene).plotArea);
  EXPECT_LT(ink.darkShare, 0.12);
  EXPECT_GT(ink.meanLightness, 0.8);
  std::printf("1,000 threats: %.1f %% dark, mean lightness %.3f\n", 100 * ink.darkShare,
              ink.meanLightness);
}

TEST(GoldenDensity, Uniform1000MissionWithHeat) {
  testing::expectMatchesGolden(renderer().render(missionFigure(mission1000(), true)),
                               "figure/uniform-1000-heat.png");
}

// One test, so that the 100,000-threat mission (about 5 s) is run once.
TEST(GoldenDensity, Uniform100000Mission) {
  const sim::World w = testing::finishedScaleWorld(100000, 7);
  ASSERT_EQ(w.outcome(), sim::Outcome::AllTargetsHit);
  const render::Scene scene = missionFigure(w, false);
  for (const render::Marker& m : scene.markers) {
    EXPECT_NE(m.shape, render::MarkerShape::Triangle) << "no threat markers at this density";
  }
  for (const render::Label& l : scene.labels) EXPECT_EQ(l.text, "T1") << "no threat ids";
  const render::Image image = renderer().render(scene);
  testing::expectMatchesGolden(image, "figure/uniform-100000-mission.png");
  // 100,000 kill zones and a quarter of a million edges, and still a white figure with a light
  // red layer: what is dark is the tracks, the legend's text and the marks (drawn the paper's
  // way, markers and ids would cover the whole plot).
  const Ink ink = inkOf(image, renderer().layoutFor(scene).plotArea);
  EXPECT_LT(ink.darkShare, 0.04);
  EXPECT_GT(ink.meanLightness, 0.85);
  std::printf("100,000 threats: %.1f %% dark, mean lightness %.3f\n", 100 * ink.darkShare,
              ink.meanLightness);

  testing::expectMatchesGolden(renderer().render(missionFigure(w, true)),
                               "figure/uniform-100000-heat.png");
}

}  // namespace
}  // namespace uav::figure

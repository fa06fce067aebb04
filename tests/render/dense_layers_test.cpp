// The parts of the renderer dense figures lean on: labels drawn only where they fit, kill
// zones as one translucent layer (covered on the CPU), the heat map and its colour bar.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "render/colormap.h"
#include "render/coverage_raster.h"
#include "render/figure_renderer.h"
#include "render/label_placement.h"

namespace uav::render {
namespace {

constexpr int kSize = 400;

FigureRenderer& renderer() {
  static FigureRenderer instance(kSize, kSize);
  return instance;
}

std::array<int, 3> pixelAtKm(const Image& image, const PlotTransform& t, double xKm, double yKm) {
  const PixelPoint p = t.toPixel(PointKm(xKm, yKm));
  const std::uint8_t* c =
      image.pixel(static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y)));
  return {c[0], c[1], c[2]};
}

Scene emptyScene() {
  Scene scene;
  scene.view = ViewRect{0.0, 0.0, 100.0, 100.0};
  return scene;
}

PixelRect box(float x, float y, float w, float h) {
  return PixelRect{x, y, x + w, y + h};
}

// --- label placement ------------------------------------------------------------------------

TEST(LabelPlacement, DrawnBoxesNeverClashAndTheCapHolds) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> at(0.0f, 380.0f), size(8.0f, 40.0f);
  std::vector<LabelBox> labels;
  for (int i = 0; i < 2000; ++i)
    labels.push_back({box(at(rng), at(rng), size(rng), 13.0f), i % 10 != 0});
  const std::vector<LabelObstacle> obstacles = {{box(250, 10, 120, 90), kLabelGapPx},
                                                {box(100, 100, 4, 4), 0.0f}};
  const PixelRect area{0, 0, 400, 400};
  const std::vector<bool> drawn = placeLabels(labels, obstacles, area, 60);
  size_t ifRoom = 0;
  for (size_t i = 0; i < labels.size(); ++i) {
    if (!labels[i].ifRoom) {
      EXPECT_TRUE(drawn[i]) << "an Always label is always drawn";
      continue;
    }
    if (!drawn[i]) continue;
    ++ifRoom;
    const PixelRect& b = labels[i].box;
    EXPECT_TRUE(b.x0 >= area.x0 && b.y0 >= area.y0 && b.x1 <= area.x1 && b.y1 <= area.y1);
    for (const LabelObstacle& o : obstacles) EXPECT_FALSE(boxesClash(b, o.box, o.gapPx)) << i;
    for (size_t j = 0; j < labels.size(); ++j) {
      if (j != i && drawn[j]) {
        EXPECT_FALSE(boxesClash(b, labels[j].box, kLabelGapPx)) << i << " " << j;
      }
    }
  }
  EXPECT_EQ(ifRoom, 60u) << "2000 candidates over a 400 px plot fill the cap";
}

TEST(LabelPlacement, EarlierLabelsWinAndTheCapCountsOnlyIfRoomLabels) {
  // Two overlapping labels: the first in order is drawn.
  std::vector<bool> d = placeLabels({{box(10, 10, 30, 13), true}, {box(20, 12, 30, 13), true}}, {},
                                    {0, 0, 400, 400}, 60);
  EXPECT_TRUE(d[0]);
  EXPECT_FALSE(d[1]);
  // An Always label is drawn even where it clashes; an IfRoom one keeps off it.
  d = placeLabels({{box(20, 12, 30, 13), true}, {box(10, 10, 30, 13), false}}, {}, {0, 0, 400, 400},
                  60);
  EXPECT_FALSE(d[0]);
  EXPECT_TRUE(d[1]);
  // 100 separate labels, cap 10: the first ten.
  std::vector<LabelBox> row;
  for (int i = 0; i < 100; ++i) row.push_back({box(6.0f * i, 6.0f * i, 3, 3), true});
  d = placeLabels(row, {}, {0, 0, 400, 400}, 10);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(d[i], i < 10) << i;
  // Off the plot, even partly: not drawn.
  d = placeLabels({{box(390, 10, 30, 13), true}}, {}, {0, 0, 400, 400}, 60);
  EXPECT_FALSE(d[0]);
}

// --- CPU coverage ---------------------------------------------------------------------------

TEST(CoverageRaster, DiscsAreCoveredAsTheShaderDoesAndOverlapsTakeTheMax) {
  CoverageRaster raster(0, 0, 32, 32);
  raster.addDiscs({{10.3f, 12.7f, 4.0f}, {13.0f, 12.7f, 4.0f}});
  std::vector<std::uint8_t> a;
  raster.alpha8(1.0f, a);
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) {
      auto cover = [&](float cx) {
        const float d = std::hypot(x + 0.5f - cx, y + 0.5f - 12.7f);
        return std::clamp(4.0f - d + 0.5f, 0.0f, 1.0f);
      };
      const int expected = static_cast<int>(std::max(cover(10.3f), cover(13.0f)) * 255.0f + 0.5f);
      EXPECT_NEAR(a[y * 32 + x], expected, 1) << x << "," << y;
    }
  }
  // A sub-pixel disc keeps its ink: the sum of its coverage is about its area.
  CoverageRaster tiny(0, 0, 8, 8);
  tiny.addDiscs({{4.2f, 3.9f, 0.3f}});
  tiny.alpha8(1.0f, a);
  double ink = 0.0;
  for (std::uint8_t v : a) ink += v / 255.0;
  EXPECT_NEAR(ink, 3.14159 * 0.3 * 0.3, 0.12);
}

TEST(CoverageRaster, TheSameImageWhateverTheNumberOfThreads) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> at(0.0f, 200.0f), r(0.2f, 3.0f);
  std::vector<DiscInstance> discs;
  for (int i = 0; i < 6000; ++i) discs.push_back({at(rng), at(rng), r(rng)});
  CoverageRaster together(0, 0, 200, 200), apart(0, 0, 200, 200);
  together.addDiscs(discs);                        // enough discs for two threads
  for (size_t i = 0; i < discs.size(); i += 1000)  // too few each time: one thread
    apart.addDiscs(std::vector<DiscInstance>(discs.begin() + i, discs.begin() + i + 1000));
  std::vector<std::uint8_t> a, b;
  together.alpha8(0.3f, a);
  apart.alpha8(0.3f, b);
  EXPECT_EQ(a, b);
}

TEST(CoverageRaster, SegmentsAreCapsulesOfTheStroke) {
  CoverageRaster raster(0, 0, 40, 20);
  raster.addSegments({{5.0f, 10.0f, 35.0f, 10.0f, 0.0f, 30.0f}}, 3.0f);
  std::vector<std::uint8_t> a;
  raster.alpha8(1.0f, a);
  EXPECT_EQ(a[9 * 40 + 20], 255) << "on the line";
  EXPECT_EQ(a[4 * 40 + 20], 0) << "5 px off a 3 px line";
  EXPECT_EQ(a[9 * 40 + 1], 0) << "beyond the round cap";
  EXPECT_GT(a[9 * 40 + 4], 0) << "within the round cap";
}

// --- GL: the union layer, the heat map ------------------------------------------------------

TEST(DiscUnion, OverlapsAreNoDarkerThanOneDisc) {
  Scene scene = emptyScene();
  scene.discUnions.push_back(
      {{{PointKm(40, 50), 15.0}, {PointKm(60, 50), 15.0}}, palette::killZoneFill});
  const Image image = renderer().render(scene);
  const PlotTransform t = renderer().layoutFor(scene).transform;
  const auto alone = pixelAtKm(image, t, 30, 50), both = pixelAtKm(image, t, 50, 50);
  EXPECT_EQ(alone, both) << "the union is blended once";
  EXPECT_LT(alone[1], 250) << "and it is drawn";
  // Circles, each blended, do darken where they overlap: the union is what makes the difference.
  Scene circles = emptyScene();
  circles.circles.push_back(
      {PointKm(40, 50), 15.0, palette::killZoneFill, Color{0, 0, 0, 0}, 0.0f});
  circles.circles.push_back(
      {PointKm(60, 50), 15.0, palette::killZoneFill, Color{0, 0, 0, 0}, 0.0f});
  const Image c = renderer().render(circles);
  EXPECT_LT(pixelAtKm(c, t, 50, 50)[1], pixelAtKm(c, t, 30, 50)[1]);
  EXPECT_NEAR(pixelAtKm(c, t, 30, 50)[1], alone[1], 2) << "one disc alone looks the same";
}

TEST(HeatMap, CellsTakeTheColourMapAndTheColourBarSitsRightOfThePlot) {
  Scene scene = emptyScene();
  const PlotLayout without = renderer().layoutFor(scene);
  HeatMap heat;
  heat.columns = 2;
  heat.rows = 1;
  heat.values = {0.0f, 1.0f};  // left cell at the bottom of the map, right cell at the top
  heat.extentKm = scene.view;
  heat.low = 0.0f;
  heat.high = 1.0f;
  heat.ticks = {{0.0f, "1"}, {1.0f, "10"}};
  heat.title = "density";
  scene.heat = heat;
  const PlotLayout with = renderer().layoutFor(scene);
  EXPECT_LT(with.plotArea.width(), without.plotArea.width()) << "room made for the colour bar";
  const Image image = renderer().render(scene);
  auto near = [](const std::array<int, 3>& got, const Color& want) {
    return std::abs(got[0] - want.r * 255) <= 3 && std::abs(got[1] - want.g * 255) <= 3 &&
           std::abs(got[2] - want.b * 255) <= 3;
  };
  // Left of the left cell's centre and right of the right one's: the ends of the map (clamped);
  // half way: interpolated between the cells' values, then mapped.
  EXPECT_TRUE(near(pixelAtKm(image, with.transform, 10, 50), magma(0.0f)));
  EXPECT_TRUE(near(pixelAtKm(image, with.transform, 90, 50), magma(1.0f)));
  EXPECT_TRUE(near(pixelAtKm(image, with.transform, 50, 50), magma(0.5f)));
  // The bar: in the right margin, dark at the bottom, light at the top.
  const int x = static_cast<int>(with.plotArea.x1) + 18;
  const std::uint8_t* top = image.pixel(x, static_cast<int>(with.plotArea.y0) + 3);
  const std::uint8_t* bottom = image.pixel(x, static_cast<int>(with.plotArea.y1) - 3);
  EXPECT_GT(top[0] + top[1] + top[2], 600);
  EXPECT_LT(bottom[0] + bottom[1] + bottom[2], 60);
}

}  // namespace
}  // namespace uav::render

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>

#include "io/errors.h"
#include "render/async_png_writer.h"
#include "render/figure_renderer.h"
#include "render/image_compare.h"
#include "render/plot_layout.h"
#include "render/png_reader.h"
#include "render/png_writer.h"
#include "render/synthetic_scene.h"
#include "render/video_writer.h"

namespace uav::render {
namespace {

namespace fs = std::filesystem;

constexpr int kSize = 400;

FigureRenderer& renderer() {
  static FigureRenderer instance(kSize, kSize);
  return instance;
}

std::array<int, 3> pixelAt(const Image& image, int x, int y) {
  const std::uint8_t* p = image.pixel(x, y);
  return {p[0], p[1], p[2]};
}

std::array<int, 3> pixelAtKm(const Image& image, const PlotTransform& t, double xKm, double yKm) {
  const PixelPoint p = t.toPixel(PointKm(xKm, yKm));
  return pixelAt(image, static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y)));
}

bool isWhite(const std::array<int, 3>& c) {
  return c[0] == 255 && c[1] == 255 && c[2] == 255;
}

// A fresh, empty directory under the system temp dir.
fs::path tempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("uavsim_render_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Scene emptyScene() {
  Scene scene;
  scene.view = ViewRect{0.0, 0.0, 100.0, 100.0};
  return scene;
}

TEST(Render, RedPolylineDrawsRedPixelsAlongIt) {
  Scene scene = emptyScene();
  Polyline line;
  line.pointsKm = {PointKm(10, 50), PointKm(50, 50), PointKm(90, 70)};
  line.color = Color::hex(0xFF0000);
  line.widthPx = 3.0f;
  scene.polylines.push_back(line);
  const Image image = renderer().render(scene);
  const PlotTransform t = renderer().layoutFor(scene).transform;
  for (double x : {12.0, 30.0, 48.0}) {
    const auto c = pixelAtKm(image, t, x, 50.0);
    EXPECT_GT(c[0], 230) << "x=" << x;
    EXPECT_LT(c[1], 40) << "x=" << x;
    EXPECT_LT(c[2], 40) << "x=" << x;
  }
  const auto onSlope = pixelAtKm(image, t, 70.0, 60.0);
  EXPECT_GT(onSlope[0], 200);
  EXPECT_LT(onSlope[1], 90);
  // A few pixels off the line: untouched.
  EXPECT_TRUE(isWhite(pixelAtKm(image, t, 30.0, 53.0)));
  EXPECT_TRUE(isWhite(pixelAtKm(image, t, 30.0, 47.0)));
}

TEST(Render, FilledCircleCentreHasFillColour) {
  Scene scene = emptyScene();
  Circle opaque;
  opaque.centreKm = PointKm(30, 30);
  opaque.radiusKm = 10;
  opaque.fill = Color::hex(0x3366CC);
  scene.circles.push_back(opaque);
  Circle translucent;
  translucent.centreKm = PointKm(70, 70);
  translucent.radiusKm = 10;
  translucent.fill = Color::hex(0x000000, 0.5f);
  translucent.stroke = Color::hex(0x000000, 0.0f);
  scene.circles.push_back(translucent);
  const Image image = renderer().render(scene);
  const PlotTransform t = renderer().layoutFor(scene).transform;
  const auto c = pixelAtKm(image, t, 30, 30);
  EXPECT_NEAR(c[0], 0x33, 1);
  EXPECT_NEAR(c[1], 0x66, 1);
  EXPECT_NEAR(c[2], 0xCC, 1);
  const auto half = pixelAtKm(image, t, 70, 70);  // black at 50% over white
  for (int channel : half) EXPECT_NEAR(channel, 128, 2);
  // Round: as far inside along a diagonal as along an axis.
  EXPECT_EQ(pixelAtKm(image, t, 30 + 9.0 / std::numbers::sqrt2, 30 + 9.0 / std::numbers::sqrt2), c);
  EXPECT_TRUE(isWhite(
      pixelAtKm(image, t, 30 + 11.5 / std::numbers::sqrt2, 30 + 11.5 / std::numbers::sqrt2)));
}

TEST(Render, BackgroundIsWhiteAwayFromEverything) {
  const Scene scene = syntheticFigureScene();
  const Image image = renderer().render(scene);
  const PlotLayout layout = renderer().layoutFor(scene);
  // Inside the plot, in an empty spot of the synthetic figure, and in the figure's corners.
  EXPECT_TRUE(isWhite(pixelAtKm(image, layout.transform, 5.0, 90.0)));
  EXPECT_TRUE(isWhite(pixelAt(image, 1, 1)));
  EXPECT_TRUE(isWhite(pixelAt(image, kSize - 2, kSize - 2)));
  EXPECT_TRUE(isWhite(pixelAt(image, kSize - 2, 1)));
}

TEST(Render, DrawOrderIsCirclesThenLinesThenMarkers) {
  Scene scene = emptyScene();
  Circle c;
  c.centreKm = PointKm(50, 50);
  c.radiusKm = 20;
  c.fill = Color::hex(0x0000FF);
  scene.circles.push_back(c);
  Polyline line;
  line.pointsKm = {PointKm(20, 50), PointKm(80, 50)};
  line.color = Color::hex(0x00FF00);
  line.widthPx = 5.0f;
  scene.polylines.push_back(line);
  Marker m;
  m.positionKm = PointKm(60, 50);
  m.shape = MarkerShape::Square;
  m.sizePx = 16;
  m.fill = Color::hex(0xFF0000);
  m.stroke = Color::hex(0xFF0000);
  scene.markers.push_back(m);
  const Image image = renderer().render(scene);
  const PlotTransform t = renderer().layoutFor(scene).transform;
  EXPECT_EQ(pixelAtKm(image, t, 50, 60), (std::array<int, 3>{0, 0, 255}));
  EXPECT_EQ(pixelAtKm(image, t, 40, 50), (std::array<int, 3>{0, 255, 0}));
  EXPECT_EQ(pixelAtKm(image, t, 60, 50), (std::array<int, 3>{255, 0, 0}));
}

TEST(Render, DashedLineHasGapsSolidLineHasNone) {
  Scene scene = emptyScene();
  Polyline dashed;
  dashed.pointsKm = {PointKm(10, 40), PointKm(90, 40)};
  dashed.color = Color::hex(0x000000);
  dashed.widthPx = 2.0f;
  dashed.style = LineStyle::Dashed;
  scene.polylines.push_back(dashed);
  Polyline solid = dashed;
  solid.pointsKm = {PointKm(10, 60), PointKm(90, 60)};
  solid.style = LineStyle::Solid;
  scene.polylines.push_back(solid);
  const Image image = renderer().render(scene);
  const PlotTransform t = renderer().layoutFor(scene).transform;
  int dashedDark = 0;
  int dashedLight = 0;
  int solidLight = 0;
  const PixelPoint a = t.toPixel(PointKm(12, 40));
  const PixelPoint b = t.toPixel(PointKm(88, 40));
  const int yDashed = static_cast<int>(std::floor(a.y));
  const int ySolid = static_cast<int>(std::floor(t.toPixel(PointKm(12, 60)).y));
  for (int x = static_cast<int>(a.x); x <= static_cast<int>(b.x); ++x) {
    const int v = pixelAt(image, x, yDashed)[0];
    dashedDark += v < 60;
    dashedLight += v > 200;
    solidLight += pixelAt(image, x, ySolid)[0] > 60;
  }
  EXPECT_GT(dashedDark, 50);
  EXPECT_GT(dashedLight, 30);
  EXPECT_EQ(solidLight, 0);
}

TEST(Render, AircraftPointsAlongItsHeading) {
  Scene scene = emptyScene();
  Marker m;
  m.positionKm = PointKm(30, 50);
  m.shape = MarkerShape::Aircraft;
  m.sizePx = 40;
  m.fill = Color::hex(0x000000);
  m.stroke = Color::hex(0x000000);
  m.headingRad = 0.0;  // nose towards +x
  scene.markers.push_back(m);
  m.positionKm = PointKm(70, 50);
  m.headingRad = std::numbers::pi / 2;  // nose towards +y (up on screen)
  scene.markers.push_back(m);
  const Image image = renderer().render(scene);
  const PlotTransform t = renderer().layoutFor(scene).transform;
  const double nose = 0.42 * 40 / t.pxPerKm();  // km from the centre
  EXPECT_LT(pixelAtKm(image, t, 30 + nose, 50)[0], 60);
  EXPECT_TRUE(isWhite(pixelAtKm(image, t, 30, 50 + nose)));
  EXPECT_LT(pixelAtKm(image, t, 70, 50 + nose)[0], 60);
  EXPECT_TRUE(isWhite(pixelAtKm(image, t, 70 + nose, 50)));
}

TEST(Render, SameSceneGivesIdenticalBytesWhateverCameBefore) {
  SyntheticSceneSpec withHud;
  withHud.hud = true;
  const Scene a = syntheticFigureScene();
  Scene b = syntheticFigureScene(withHud);
  b.hud.rows.push_back({"a much longer key", "and a much longer value"});
  const Image first = renderer().render(a);
  const Image second = renderer().render(a);
  renderer().render(b);
  const Image third = renderer().render(a);
  EXPECT_TRUE(first == second);
  EXPECT_TRUE(first == third);
  const Image hudFirst = renderer().render(syntheticFigureScene(withHud));
  renderer().render(b);
  EXPECT_TRUE(hudFirst == renderer().render(syntheticFigureScene(withHud)));
  EXPECT_FALSE(hudFirst == first);  // the HUD shows
}

TEST(Render, ImageSizeEqualsRequestedSize) {
  for (const auto& [w, h] : {std::pair{640, 480}, std::pair{300, 200}}) {
    FigureRenderer r(w, h);
    const Image image = r.render(syntheticFigureScene());
    EXPECT_EQ(image.width, w);
    EXPECT_EQ(image.height, h);
    EXPECT_EQ(image.rgb.size(), static_cast<std::size_t>(w) * h * 3);
    EXPECT_TRUE(image.valid());
  }
}

TEST(Render, InvalidSizeAndMissingFontAreClearErrors) {
  EXPECT_THROW(FigureRenderer(0, 100), std::runtime_error);
  RenderOptions options;
  options.fontPath = "/nonexistent/NoSuchFont.ttf";
  try {
    FigureRenderer r(64, 64, options);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/NoSuchFont.ttf"), std::string::npos)
        << e.what();
  }
}

TEST(Png, WriteReadRoundTripIsExactAndDeterministic) {
  const Image image = renderer().render(syntheticFigureScene());
  const fs::path dir = tempDir("png");
  const std::string path = (dir / "figure.png").string();
  writePng(path, image);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  const Image back = readPng(path);  // throws naming the file
  EXPECT_TRUE(back == image);
  EXPECT_EQ(encodePng(image), encodePng(image));
  // A path that cannot be written, or read, is an error naming it: no bool to forget.
  try {
    writePng((dir / "no_such_dir" / "x.png").string(), image);
    ADD_FAILURE() << "wrote into a missing folder";
  } catch (const uav::io::OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_dir/x.png"), std::string::npos) << e.what();
  }
  try {
    (void)readPng((dir / "missing.png").string());
    ADD_FAILURE() << "read a missing file";
  } catch (const uav::io::InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0].rfind((dir / "missing.png").string() + ": cannot read the PNG: ", 0),
              0u)
        << e.what();
  }
  std::ofstream((dir / "text.png").string()) << "not a PNG";
  EXPECT_THROW((void)readPng((dir / "text.png").string()), uav::io::InputError);
  EXPECT_THROW(writePng(path, Image{}), std::invalid_argument);
}

TEST(Png, AsyncWriterWritesEveryFile) {
  const fs::path dir = tempDir("async");
  std::vector<Image> images;
  for (int i = 0; i < 8; ++i) {
    Image image = Image::filled(64 + i, 32, static_cast<std::uint8_t>(30 * i), 100, 200);
    image.pixel(i, i)[0] = 7;
    images.push_back(image);
  }
  {
    AsyncPngWriter writer(2, 2);  // a small queue: submit() has to wait
    for (int i = 0; i < 8; ++i) {
      writer.submit((dir / ("frame_" + std::to_string(i) + ".png")).string(), images[i]);
    }
    const PngWriteStatus status = writer.finish();
    EXPECT_TRUE(status.ok) << status.firstError;
    EXPECT_EQ(status.written, 8u);
    EXPECT_EQ(status.failed, 0u);
    // Reusable after finish(), and the first error is reported.
    writer.submit((dir / "missing_dir" / "a.png").string(), images[0]);
    writer.submit((dir / "after.png").string(), images[1]);
    const PngWriteStatus second = writer.finish();
    EXPECT_FALSE(second.ok);
    EXPECT_EQ(second.written, 1u);
    EXPECT_EQ(second.failed, 1u);
    EXPECT_NE(second.firstError.find("missing_dir"), std::string::npos) << second.firstError;
  }
  for (int i = 0; i < 8; ++i) {
    const Image back = readPng(
        (dir / ("frame_" + std::to_string(i) + ".png")).string());  // throws naming the file
    EXPECT_TRUE(back == images[i]) << i;
  }
}

TEST(Compare, CountsBadPixelsAndRms) {
  const Image expected = Image::filled(10, 10, 100, 100, 100);
  Image actual = expected;
  for (int i = 0; i < 7; ++i) actual.pixel(i, 0)[1] = 104;  // 4 > 3: bad
  for (int i = 0; i < 5; ++i) actual.pixel(i, 5)[2] = 97;   // 3: within tolerance
  const ImageComparison result = compareImages(actual, expected);
  ASSERT_TRUE(result.sameSize);
  EXPECT_EQ(result.pixels, 100u);
  EXPECT_EQ(result.badPixels, 7u);
  EXPECT_DOUBLE_EQ(result.badFraction, 0.07);
  EXPECT_NEAR(result.rms, std::sqrt((7 * 16.0 + 5 * 9.0) / 300.0), 1e-12);
  EXPECT_EQ(result.maxChannelDiff, 4);
  EXPECT_FALSE(result.within(0.001, 1.0));
  EXPECT_TRUE(compareImages(expected, expected).within(0.0, 0.0));
  EXPECT_FALSE(compareImages(Image::filled(5, 5, 0, 0, 0), expected).sameSize);

  const Image diff = diffImage(actual, expected);
  EXPECT_EQ(pixelAt(diff, 0, 0), (std::array<int, 3>{255, 0, 0}));  // bad: red
  EXPECT_EQ(pixelAt(diff, 0, 5)[2], 130);                           // small: blue, x10
  EXPECT_EQ(pixelAt(diff, 9, 9)[0], pixelAt(diff, 9, 9)[1]);        // same: grey
}

TEST(Layout, NiceTicksAndLabels) {
  EXPECT_DOUBLE_EQ(niceTickStep(100.0, 6), 20.0);
  EXPECT_DOUBLE_EQ(niceTickStep(10.0, 6), 2.0);
  EXPECT_DOUBLE_EQ(niceTickStep(3.0, 6), 0.5);
  EXPECT_DOUBLE_EQ(niceTickStep(1000.0, 4), 200.0);
  EXPECT_EQ(tickPositions(0.0, 100.0, 20.0).size(), 6u);
  EXPECT_EQ(tickPositions(-5.0, 5.0, 2.0), (std::vector<double>{-4, -2, 0, 2, 4}));
  EXPECT_EQ(formatTick(40.0, 20.0), "40");
  EXPECT_EQ(formatTick(1.5, 0.5), "1.5");
  EXPECT_EQ(formatTick(0.25, 0.25), "0.25");
  EXPECT_EQ(formatTick(-1e-17, 0.5), "0.0");
}

TEST(Layout, PlotAreaKeepsAspectRatio) {
  Scene scene = emptyScene();
  scene.view = ViewRect{0.0, 0.0, 200.0, 100.0};
  FigureRenderer r(640, 480);
  const PlotLayout layout = r.layoutFor(scene);
  EXPECT_NEAR(layout.plotArea.width() / layout.plotArea.height(), 2.0, 0.02);
  EXPECT_GE(layout.plotArea.x0, 0.0f);
  EXPECT_LE(layout.plotArea.x1, 640.0f);
  const PixelPoint a = layout.transform.toPixel(PointKm(0, 0));
  const PixelPoint b = layout.transform.toPixel(PointKm(200, 100));
  EXPECT_NEAR(a.x, layout.plotArea.x0, 1e-3);
  EXPECT_NEAR(a.y, layout.plotArea.y1, 1e-3);
  EXPECT_NEAR(b.x, layout.plotArea.x1, 0.6);
  EXPECT_NEAR(b.y, layout.plotArea.y0, 0.6);
}

bool haveProgram(const char* name) {
  return !findExecutable(name).empty();
}

// First line of a command's output.
std::string run(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return "";
  char line[256] = {0};
  if (std::fgets(line, sizeof(line), pipe.get()) == nullptr) return "";
  std::string text = line;
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

TEST(Video, Mp4HasEveryFrame) {
  if (!haveProgram("ffmpeg") || !haveProgram("ffprobe")) GTEST_SKIP() << "ffmpeg/ffprobe absent";
  const fs::path dir = tempDir("video");
  const std::string path = (dir / "frames.mp4").string();
  constexpr int kFrames = 12;
  {
    VideoWriter video(path, 96, 64);
    for (int i = 0; i < kFrames; ++i) {
      ASSERT_TRUE(video.addFrame(Image::filled(96, 64, static_cast<std::uint8_t>(20 * i), 50, 90)));
    }
    const VideoResult result = video.close();
    EXPECT_TRUE(result.ok) << result.error;
    EXPECT_EQ(result.exitStatus, 0);
    EXPECT_EQ(result.frames, static_cast<std::size_t>(kFrames));
  }
  const std::string counted =
      run("ffprobe -v error -select_streams v:0 -count_frames -show_entries "
          "stream=nb_read_frames -of csv=p=0 '" +
          path + "'");
  EXPECT_EQ(counted, std::to_string(kFrames));
}

TEST(Video, GifAndOddSizes) {
  if (!haveProgram("ffmpeg")) GTEST_SKIP() << "ffmpeg absent";
  const fs::path dir = tempDir("video_gif");
  {
    VideoWriter gif((dir / "a.gif").string(), 33, 21, VideoOptions{.fps = 10});
    for (int i = 0; i < 4; ++i) gif.addFrame(Image::filled(33, 21, 255, 0, 0));
    EXPECT_FALSE(gif.addFrame(Image::filled(8, 8, 0, 0, 0)));  // wrong size
    const VideoResult result = gif.close();
    EXPECT_FALSE(result.ok);  // the wrong-size frame is reported
    EXPECT_EQ(result.exitStatus, 0);
    EXPECT_NE(result.error.find("does not match"), std::string::npos) << result.error;
  }
  EXPECT_GT(fs::file_size(dir / "a.gif"), 0u);
  {
    VideoWriter padded((dir / "odd.mp4").string(), 33, 21);  // padded to 34x22
    for (int i = 0; i < 3; ++i) padded.addFrame(Image::filled(33, 21, 0, 0, 255));
    const VideoResult result = padded.close();
    EXPECT_TRUE(result.ok) << result.error;
  }
  VideoOptions strict;
  strict.padToEven = false;
  EXPECT_THROW(VideoWriter((dir / "odd2.mp4").string(), 33, 21, strict), std::runtime_error);
  EXPECT_THROW(VideoWriter((dir / "a.avi").string(), 32, 32), std::runtime_error);
  VideoOptions missing;
  missing.ffmpeg = "no-such-ffmpeg-binary";
  try {
    VideoWriter v((dir / "b.mp4").string(), 32, 32, missing);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("ffmpeg not found"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace uav::render

namespace uav::render {
namespace {

// Mesa's rasterizer threads are not copied by fork(): a child of a process that has rendered
// would wait for them for ever in its first frame. It gets a clear error instead (a campaign's
// workers are forked by a process that never renders, see src/campaign/campaign_runner.cpp).
TEST(Render, AContextInAChildForkedAfterRenderingIsAnErrorNotAHang) {
  (void)renderer().render(emptyScene());  // this process has rendered
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    alarm(30);  // a hang ends the child with SIGALRM, which fails the test
    try {
      FigureRenderer child(64, 64);
      _exit(1);
    } catch (const std::runtime_error& e) {
      _exit(std::string(e.what()).find("forked") != std::string::npos ? 0 : 2);
    }
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "the child was killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

}  // namespace
}  // namespace uav::render

// The viewer on a real X server (a private Xvfb per test process): the window shows exactly the
// headless pixels, the panel changes only its own rectangle, and `uavsim view` without a display
// exits 2 with a clear message.
//
// Exact comparisons hold because Xvfb's screen is 24-bit TrueColor: 8 bits per channel, so the
// RGB8 image goes into the window and comes back from XGetImage unchanged (X11Window checks it).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <thread>

#include "render/image_compare.h"
#include "render/png_reader.h"
#include "viewer/control_panel.h"
#include "viewer/x11_window.h"
#include "xvfb.h"

// Last: Xlib's macros (None, Bool, Status) would clash with the headers above.
#include <X11/Xlib.h>
#include <X11/Xutil.h>

namespace uav::viewer {
namespace {

namespace fs = std::filesystem;

class ViewerX11 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { xvfb_ = std::make_unique<testing::Xvfb>(); }
  static void TearDownTestSuite() { xvfb_.reset(); }

  static const std::string& display() { return xvfb_->display(); }

  static fs::path tmp(const std::string& name) {
    const fs::path dir =
        fs::path(UAVSIM_TEST_TMP) / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(dir);
    return dir / name;
  }

  struct Run {
    int status = -1;
    std::string out;
    std::string err;
  };

  /// Runs `uavsim ARGS` with `env` in front (e.g. "DISPLAY=:3"), at most 120 s.
  static Run uavsim(const std::string& env, const std::string& args) {
    const fs::path out = tmp("stdout.txt"), err = tmp("stderr.txt");
    const std::string cmd = env + " timeout 120 " + UAVSIM_EXE + " " + args + " >" + out.string() +
                            " 2>" + err.string();
    Run r;
    const int raw = std::system(cmd.c_str());
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }

  static std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  static render::Image png(const fs::path& p) {
    return render::readPng(p.string());  // throws naming the file
  }

  static render::Image headless(const std::string& args) {
    const fs::path expected = tmp("headless.png");
    const Run r = uavsim("", "render " + args + " --out " + expected.string());
    EXPECT_EQ(r.status, 0) << r.err;
    return png(expected);
  }

  static std::unique_ptr<testing::Xvfb> xvfb_;
};

std::unique_ptr<testing::Xvfb> ViewerX11::xvfb_;

/// "panel at X,Y size WxH" from the screenshot line.
PanelRect panelFrom(const std::string& out) {
  std::smatch m;
  PanelRect r;
  if (std::regex_search(out, m,
                        std::regex(R"(panel at ([0-9.]+),([0-9.]+) size ([0-9.]+)x([0-9.]+))"))) {
    r = {std::stof(m[1]), std::stof(m[2]), std::stof(m[3]), std::stof(m[4]), true};
  }
  return r;
}

TEST_F(ViewerX11, WindowShowsAnImageExactly) {
  X11Window window("uavsim test", 320, 200, display());
  EXPECT_EQ(window.bitsPerChannel(), 8);
  render::Image image = render::Image::filled(320, 200, 255, 255, 255);
  for (int y = 0; y < 200; ++y) {
    for (int x = 0; x < 320; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      p[0] = static_cast<std::uint8_t>(x);
      p[1] = static_cast<std::uint8_t>(y);
      p[2] = static_cast<std::uint8_t>(x ^ y);
    }
  }
  window.present(image);
  window.pollEvents();
  EXPECT_TRUE(window.readBack(320, 200) == image);
  EXPECT_FALSE(window.closeRequested());
  EXPECT_EQ(window.width(), 320);
  EXPECT_EQ(window.height(), 200);
  // Reading outside the window is an error, not the end of the process.
  EXPECT_THROW(window.readBack(2000, 2000), X11Error);
}

/// Another X client, as a window manager or a user would be: finds a window by its title.
class OtherClient {
 public:
  explicit OtherClient(const std::string& display) : d_(XOpenDisplay(display.c_str())) {}
  ~OtherClient() {
    if (d_ != nullptr) XCloseDisplay(d_);
  }
  Display* display() const { return d_; }
  Window find(const std::string& title) const {
    Window root = DefaultRootWindow(d_), parent = 0, *children = nullptr;
    unsigned n = 0;
    Window found = 0;
    if (XQueryTree(d_, root, &root, &parent, &children, &n) == 0) return 0;
    for (unsigned i = 0; i < n && found == 0; ++i) {
      char* name = nullptr;
      if (XFetchName(d_, children[i], &name) != 0 && name != nullptr) {
        if (title == name) found = children[i];
        XFree(name);
      }
    }
    if (children != nullptr) XFree(children);
    return found;
  }

 private:
  Display* d_;
};

/// Polls `window` until `done()` or 5 s pass.
template <class Done>
bool pollUntil(X11Window& window, Done done) {
  for (int i = 0; i < 500 && !done(); ++i) {
    window.waitForEvents(0.01);
    window.pollEvents();
  }
  return done();
}

TEST_F(ViewerX11, WindowManagerCloseAndResizeArrive) {
  X11Window window("uavsim close test", 300, 200, display());
  OtherClient other(display());
  ASSERT_NE(other.display(), nullptr);
  const Window w = other.find("uavsim close test");
  ASSERT_NE(w, 0u);

  XResizeWindow(other.display(), w, 420, 260);
  XFlush(other.display());
  EXPECT_TRUE(pollUntil(window, [&] { return window.width() == 420 && window.height() == 260; }))
      << window.width() << "x" << window.height();
  EXPECT_FALSE(window.closeRequested());

  // WM_DELETE_WINDOW, as a window manager sends it when the close button is pressed.
  XEvent e{};
  e.xclient.type = ClientMessage;
  e.xclient.window = w;
  e.xclient.message_type = XInternAtom(other.display(), "WM_PROTOCOLS", False);
  e.xclient.format = 32;
  e.xclient.data.l[0] = static_cast<long>(XInternAtom(other.display(), "WM_DELETE_WINDOW", False));
  e.xclient.data.l[1] = CurrentTime;
  XSendEvent(other.display(), w, False, NoEventMask, &e);
  XFlush(other.display());
  EXPECT_TRUE(pollUntil(window, [&] { return window.closeRequested(); }));
}

TEST_F(ViewerX11, ExposeRepaintsTheLastImage) {
  X11Window window("uavsim expose test", 200, 100, display());
  const render::Image image = render::Image::filled(200, 100, 10, 200, 30);
  window.present(image);
  OtherClient other(display());
  const Window w = other.find("uavsim expose test");
  ASSERT_NE(w, 0u);
  // Clearing with exposures = True paints the background (white) and sends Expose.
  XClearArea(other.display(), w, 0, 0, 0, 0, True);
  XFlush(other.display());
  XSync(other.display(), False);
  window.waitForEvents(1.0);
  window.pollEvents();
  EXPECT_TRUE(pollUntil(window, [&] { return window.readBack(200, 100) == image; }));
}

TEST_F(ViewerX11, ScreenshotWithoutPanelEqualsTheHeadlessRender) {
  const fs::path shot = tmp("view.png");
  const Run r = uavsim("DISPLAY=" + display(),
                       "view scenarios/paper-fig4.json --play-to 6000 --size 640x480 "
                       "--no-panel --screenshot " +
                           shot.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("at t = 6000 s, 640x480 px"), std::string::npos) << r.out;
  const render::Image viewed = png(shot);
  const render::Image expected = headless("scenarios/paper-fig4.json --at 6000 --size 640x480");
  const render::ImageComparison c = render::compareImages(viewed, expected, 0);
  EXPECT_TRUE(c.sameSize);
  EXPECT_EQ(c.badPixels, 0u) << c.summary();
  EXPECT_TRUE(viewed == expected);
}

TEST_F(ViewerX11, ScreenshotWithLayersHiddenEqualsTheHeadlessRender) {
  const fs::path shot = tmp("view.png");
  const std::string draw = "--size 500x400 --hide voronoi,legend --no-hud";
  const Run r =
      uavsim("DISPLAY=" + display(), "view scenarios/k-change.json --play-to 3000 --no-panel " +
                                         draw + " --screenshot " + shot.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(png(shot) == headless("scenarios/k-change.json --at 3000 " + draw));
}

/// The panel's pixels differ from the headless image inside its rectangle only.
void expectPanelOnlyInside(const render::Image& viewed, const render::Image& expected,
                           const PanelRect& p) {
  ASSERT_TRUE(viewed.width == expected.width && viewed.height == expected.height);
  ASSERT_TRUE(p.visible);
  size_t inside = 0, outside = 0;
  for (int y = 0; y < viewed.height; ++y) {
    for (int x = 0; x < viewed.width; ++x) {
      if (std::memcmp(viewed.pixel(x, y), expected.pixel(x, y), 3) == 0) continue;
      // One pixel of slack for the anti-aliased border.
      const bool in =
          x >= p.x - 1 && x < p.x + p.width + 1 && y >= p.y - 1 && y < p.y + p.height + 1;
      ++(in ? inside : outside);
    }
  }
  EXPECT_EQ(outside, 0u);
  EXPECT_GT(static_cast<double>(inside), 0.3 * p.width * p.height) << inside << " differing pixels";
}

TEST_F(ViewerX11, OpenPanelChangesOnlyItsRectangle) {
  const fs::path shot = tmp("view.png");
  const Run r = uavsim("DISPLAY=" + display(),
                       "view scenarios/paper-fig4.json --play-to 6000 --size 640x480 "
                       "--open-panel --screenshot " +
                           shot.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const PanelRect p = panelFrom(r.out);
  ASSERT_TRUE(p.visible) << r.out;
  // Open: a real panel in the top-right corner, not the whole window.
  EXPECT_GT(p.width, 150.0f);
  EXPECT_GT(p.height, 150.0f);
  EXPECT_LT(p.width * p.height, 0.35f * 640 * 480);
  EXPECT_NEAR(p.x + p.width, 640.0f, 10.0f);
  EXPECT_LT(p.y, 10.0f);
  expectPanelOnlyInside(png(shot), headless("scenarios/paper-fig4.json --at 6000 --size 640x480"),
                        p);
}

TEST_F(ViewerX11, CollapsedPanelIsASmallTab) {
  const fs::path shot = tmp("view.png");
  const Run r = uavsim("DISPLAY=" + display(),
                       "view scenarios/paper-fig4.json --play-to 6000 --size 640x480 "
                       "--screenshot " +
                           shot.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const PanelRect p = panelFrom(r.out);
  ASSERT_TRUE(p.visible) << r.out;
  EXPECT_LT(p.width, 120.0f);
  EXPECT_LT(p.height, 30.0f);
  expectPanelOnlyInside(png(shot), headless("scenarios/paper-fig4.json --at 6000 --size 640x480"),
                        p);
}

TEST_F(ViewerX11, PlaysLiveForFramesThenExits) {
  const fs::path shot = tmp("view.png");
  const Run r = uavsim("DISPLAY=" + display(),
                       "view scenarios/paper-fig4.json --size 320x240 --speed 5000 "
                       "--frames 20 --screenshot " +
                           shot.string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex(R"(at t = ([0-9.]+) s)"))) << r.out;
  EXPECT_GT(std::stod(m[1]), 0.0);  // the world moved while the frames were shown
  EXPECT_EQ(png(shot).width, 320);
  // Paused, the same frame count leaves the world where it started.
  const Run paused =
      uavsim("DISPLAY=" + display(),
             "view scenarios/paper-fig4.json --size 320x240 --paused --frames 5 --screenshot " +
                 shot.string());
  ASSERT_EQ(paused.status, 0) << paused.err;
  EXPECT_NE(paused.out.find("at t = 0 s"), std::string::npos) << paused.out;
}

TEST_F(ViewerX11, AResizedWindowShowsTheHeadlessRenderAtItsNewSize) {
  const fs::path shot = tmp("view.png");
  Run r;
  // 180 frames at 60 per second: about 3 s in which to resize it.
  std::thread viewer([&] {
    r = uavsim("DISPLAY=" + display(),
               "view scenarios/paper-fig4.json --play-to 6000 --paused --size 640x480 "
               "--no-panel --frames 180 --screenshot " +
                   shot.string());
  });
  OtherClient other(display());
  Window w = 0;
  for (int i = 0; i < 300 && w == 0; ++i) {
    w = other.find("uavsim view: paper-fig4");
    if (w == 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (w != 0) {
    XResizeWindow(other.display(), w, 500, 420);
    XFlush(other.display());
  }
  viewer.join();
  ASSERT_NE(w, 0u) << "the viewer's window never appeared";
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("500x420 px"), std::string::npos) << r.out;
  EXPECT_TRUE(png(shot) == headless("scenarios/paper-fig4.json --at 6000 --size 500x420"));
}

TEST_F(ViewerX11, WithoutDisplayExitsTwoWithAMessage) {
  const Run r = uavsim("env -u DISPLAY", "view scenarios/paper-fig4.json --frames 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no X display available"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("xvfb-run"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("uavsim render"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;

  // A display that does not answer is the same case.
  const Run unreachable = uavsim("DISPLAY=:9999", "view scenarios/paper-fig4.json --frames 1");
  EXPECT_EQ(unreachable.status, 2);
  EXPECT_NE(unreachable.err.find("no X display available"), std::string::npos) << unreachable.err;
  EXPECT_NE(unreachable.err.find(":9999"), std::string::npos) << unreachable.err;
}

TEST_F(ViewerX11, BadOptionsExitTwo) {
  EXPECT_EQ(uavsim("DISPLAY=" + display(), "view scenarios/paper-fig4.json --size 10x10 --frames 1")
                .status,
            2);
  EXPECT_EQ(
      uavsim("DISPLAY=" + display(), "view scenarios/paper-fig4.json --speed 1 --frames 1").status,
      2);
  EXPECT_EQ(uavsim("DISPLAY=" + display(), "view scenarios/missing.json --frames 1").status, 2);
}

// --- a team's scenario ----------------------------------------------------------------------

size_t pixelsOfColour(const render::Image& image, std::uint32_t rgb) {
  size_t n = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      n += (p[0] == ((rgb >> 16) & 0xFF) && p[1] == ((rgb >> 8) & 0xFF) && p[2] == (rgb & 0xFF));
    }
  }
  return n;
}

TEST_F(ViewerX11, TeamScreenshotWithoutPanelEqualsTheHeadlessRender) {
  const fs::path shot = tmp("view.png");
  const Run r = uavsim("DISPLAY=" + display(),
                       "view scenarios/team-paper-three-uavs.json --play-to 9000 --size 640x480 "
                       "--no-panel --screenshot " +
                           shot.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("team-paper-three-uavs at t = 9000 s, 640x480 px"), std::string::npos)
      << r.out;
  EXPECT_TRUE(png(shot) ==
              headless("scenarios/team-paper-three-uavs.json --at 9000 --size 640x480"));
}

TEST_F(ViewerX11, TeamOpenPanelChangesOnlyItsRectangle) {
  const fs::path shot = tmp("view.png");
  const Run r = uavsim("DISPLAY=" + display(),
                       "view scenarios/team-popup-loss.json --play-to 12000 --size 640x480 "
                       "--open-panel --screenshot " +
                           shot.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const PanelRect p = panelFrom(r.out);
  ASSERT_TRUE(p.visible) << r.out;
  EXPECT_NEAR(p.x + p.width, 640.0f, 10.0f);
  EXPECT_LT(p.height, 480.0f);
  expectPanelOnlyInside(png(shot),
                        headless("scenarios/team-popup-loss.json --at 12000 --size 640x480"), p);
}

TEST_F(ViewerX11, TeamFollowAndOnlyUavOptions) {
  const fs::path shot = tmp("view.png");
  const std::string view =
      "view scenarios/team-paper-three-uavs.json --play-to 9000 --size "
      "640x480 --no-panel --screenshot " +
      shot.string();
  // --only-uav UAV-2: UAV-2's colour alone of the three (palette::teamUav).
  Run r = uavsim("DISPLAY=" + display(), view + " --only-uav UAV-2");
  ASSERT_EQ(r.status, 0) << r.err;
  const render::Image only = png(shot);
  EXPECT_EQ(pixelsOfColour(only, 0x0072B2), 0u);
  EXPECT_GT(pixelsOfColour(only, 0x009E73), 200u);
  EXPECT_EQ(pixelsOfColour(only, 0xCC79A7), 0u);
  const render::Image all =
      headless("scenarios/team-paper-three-uavs.json --at 9000 --size 640x480");
  EXPECT_GT(pixelsOfColour(all, 0x0072B2), 200u);
  EXPECT_GT(pixelsOfColour(all, 0xCC79A7), 200u);
  // --follow UAV-2: another view of the field than the battlefield's.
  r = uavsim("DISPLAY=" + display(), view + " --follow UAV-2 --zoom 3");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(png(shot) == all);

  // An id the team does not have, a lone UAV's scenario, a zoom out of range: exit 2.
  r = uavsim("DISPLAY=" + display(), view + " --follow UAV-9");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--follow must be the id of one of the team's UAVs (UAV-1, UAV-2, UAV-3)"),
            std::string::npos)
      << r.err;
  r = uavsim("DISPLAY=" + display(), "view scenarios/paper-fig4.json --only-uav UAV-1 --frames 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--only-uav must be used with a team's scenario"), std::string::npos)
      << r.err;
  EXPECT_EQ(uavsim("DISPLAY=" + display(), view + " --follow UAV-1 --zoom 0.5").status, 2);
}

}  // namespace
}  // namespace uav::viewer

#include "viewer/viewer_app.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <stdexcept>
#include <thread>

#include "render/figure_renderer.h"
#include "render/png_writer.h"
#include "viewer/x11_window.h"

namespace uav::viewer {
namespace {

using Clock = std::chrono::steady_clock;

double secondsBetween(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

/// A resize is applied once the window has kept its new size this long, s: dragging a window
/// edge sends many sizes, and a new renderer (GL context, shaders, fonts) costs tens of ms.
constexpr double kResizeSettleSeconds = 0.15;
/// Frames still drawn after the last input while paused, so ImGui's hover and release states
/// settle on screen.
constexpr int kSettleFrames = 3;

}  // namespace

ViewerResult runViewer(const ViewerLaunch& launch) {
  // The window first: without a display nothing else is worth starting.
  X11Window window("uavsim view: " + launch.scenario.name, launch.width, launch.height,
                   launch.display);

  ViewerOptions options = launch.viewer;
  options.figure.widthPx = launch.width;
  options.figure.heightPx = launch.height;
  Viewer viewer(launch.scenario, options);
  if (launch.playTo >= 0.0) viewer.jumpTo(launch.playTo);

  std::unique_ptr<render::FigureRenderer> renderer;
  std::unique_ptr<ControlPanel> panel;
  bool panelShown = launch.panel;
  FrameStats stats;
  const std::function<void()> drawUi = [&] {
    if (panelShown) panel->draw(viewer, stats);
  };
  // (Re)creates the renderer at a size. A new renderer is a new ImGui context: the panel (kept,
  // with its open/collapsed state) is laid out again in the top-right corner. ImGui lays out a
  // new window in its first frame and draws it from the next: two frames are drawn and
  // dropped, so the first frame shown (and a screenshot of it) already has the panel as it stays.
  panel = std::make_unique<ControlPanel>(launch.panelCollapsed);
  auto startRenderer = [&](int w, int h) {
    renderer.reset();
    renderer = std::make_unique<render::FigureRenderer>(w, h);
    viewer.setFigureSize(w, h);
    const render::Scene scene = viewer.scene();
    for (int i = 0; i < 2; ++i) renderer->render(scene, render::UiInput{}, drawUi);
    panel->takeCommands();
  };
  startRenderer(launch.width, launch.height);

  ViewerResult result;
  const double framePeriod = 1.0 / std::max(1.0, launch.fps);
  int pendingW = window.width(), pendingH = window.height();
  Clock::time_point sizeChangedAt = Clock::now();
  Clock::time_point last = Clock::now();
  int settle = kSettleFrames;

  for (;;) {
    const Clock::time_point frameStart = Clock::now();
    window.pollEvents();
    if (window.closeRequested()) break;

    // Resizing: a new renderer at the window's size, once the size has settled.
    if (window.width() != pendingW || window.height() != pendingH) {
      pendingW = window.width();
      pendingH = window.height();
      sizeChangedAt = frameStart;
    }
    const bool sizeDiffers = pendingW != renderer->width() || pendingH != renderer->height();
    if (sizeDiffers && secondsBetween(sizeChangedAt, frameStart) >= kResizeSettleSeconds) {
      startRenderer(std::clamp(pendingW, 16, 8192), std::clamp(pendingH, 16, 8192));
      settle = kSettleFrames;
    }

    // Idle: paused, nothing happened, no frame count to meet: sleep until input arrives.
    const bool busy = viewer.playing() || window.hadEvents() || settle > 0 || launch.frames > 0 ||
                      !launch.screenshot.empty() || result.framesPresented == 0 || sizeDiffers;
    if (!busy) {
      window.waitForEvents(0.5);
      last = Clock::now();  // idle time is not simulated time owed
      continue;
    }
    settle = window.hadEvents() ? kSettleFrames : std::max(0, settle - 1);

    render::UiInput input = window.takeInput();
    const Clock::time_point now = Clock::now();
    input.deltaSeconds = std::max(1e-4, secondsBetween(last, now));
    last = now;
    if (!panelShown || !panel->wantsTextInput()) {
      for (Command c : shortcutsFor(input)) {
        if (c == Command::TogglePanel) {
          panelShown = !panelShown;
        } else {
          viewer.apply(c, renderer.get());
        }
      }
    }
    if (viewer.quitRequested()) break;
    // The first frame shows the world as started (or as --play-to left it), exactly.
    if (result.framesPresented > 0) viewer.tick(input.deltaSeconds);

    const render::Scene scene = viewer.scene();
    const Clock::time_point renderStart = Clock::now();
    const render::Image image = renderer->render(scene, input, drawUi);
    stats.renderMs = 1e3 * secondsBetween(renderStart, Clock::now());
    for (Command c : panel->takeCommands()) viewer.apply(c, renderer.get());
    window.present(image);
    ++result.framesPresented;
    result.panel = panelShown ? panel->rect() : PanelRect{};
    stats.frameMs = 1e3 * secondsBetween(frameStart, Clock::now());

    const int lastFrame = launch.frames > 0 ? launch.frames : (launch.screenshot.empty() ? 0 : 1);
    if (lastFrame > 0 && result.framesPresented >= lastFrame) {
      if (!launch.screenshot.empty()) {
        const render::Image shot = window.readBack(image.width, image.height);
        render::writePng(launch.screenshot, shot);  // io::OutputError naming it: exit 2
        result.screenshot = launch.screenshot;
        result.screenshotWidth = shot.width;
        result.screenshotHeight = shot.height;
      }
      break;
    }
    if (viewer.quitRequested()) break;

    const double spent = secondsBetween(frameStart, Clock::now());
    if (spent < framePeriod) {
      std::this_thread::sleep_for(std::chrono::duration<double>(framePeriod - spent));
    }
  }
  result.time = viewer.time();
  return result;
}

}  // namespace uav::viewer

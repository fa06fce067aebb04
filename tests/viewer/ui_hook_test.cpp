// FigureRenderer's interactive hook (render(scene, UiInput, drawUi)) and the control panel drawn
// through it, on OSMesa alone: headless pixels unchanged, input reaching ImGui, the panel's
// pixels inside its rectangle only.
#include <gtest/gtest.h>
#include <imgui.h>

#include <algorithm>
#include <cstring>

#include "figure/mission_scene.h"
#include "mouse_input.h"
#include "render/figure_renderer.h"
#include "render/image_compare.h"
#include "render/synthetic_scene.h"
#include "scenario/scenario.h"
#include "viewer/control_panel.h"
#include "viewer/viewer.h"

namespace uav::viewer {
namespace {

render::FigureRenderer& renderer() {
  static render::FigureRenderer r(640, 480);
  return r;
}

const sim::Scenario& paper() {
  static const sim::Scenario s = sim::loadScenario("scenarios/paper-fig4.json");
  return s;
}

render::Scene sceneWithHud() {
  render::SyntheticSceneSpec spec;
  render::Scene s = render::syntheticFigureScene(spec);
  s.hud.show = true;
  s.hud.rows = {{"time", "1234 s"}, {"k", "0.50"}};
  return s;
}

using testing::mouseAt;

/// Pixels that differ between a and b lie inside r (grown by `slack` px); returns how many differ.
size_t differingInside(const render::Image& a, const render::Image& b, const PanelRect& r,
                       float slack, size_t* outside) {
  size_t inside = 0;
  *outside = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      if (std::memcmp(a.pixel(x, y), b.pixel(x, y), 3) == 0) continue;
      const bool in = x >= r.x - slack && x < r.x + r.width + slack && y >= r.y - slack &&
                      y < r.y + r.height + slack;
      ++(in ? inside : *outside);
    }
  }
  return inside;
}

TEST(RendererHook, EmptyUiGivesTheHeadlessPixels) {
  const render::Scene scene = sceneWithHud();
  const render::Image headless = renderer().render(scene);
  // Pointer over the HUD and the plot, buttons held, keys, text: nothing is drawn for them.
  render::UiInput in = mouseAt(60.0f, 60.0f, true);
  in.setKeyDown(render::UiKey::Space, true);
  in.text = "abc";
  in.wheel = 2.0f;
  EXPECT_TRUE(renderer().render(scene, in, {}) == headless);
  EXPECT_TRUE(renderer().render(scene, in, [] {}) == headless);
}

TEST(RendererHook, HeadlessFramesAreUnchangedByInteractiveOnes) {
  const render::Scene scene = sceneWithHud();
  const render::Image before = renderer().render(scene);
  Viewer v(paper());
  ControlPanel panel(false);
  FrameStats stats;
  const std::function<void()> draw = [&] { panel.draw(v, stats); };
  for (int i = 0; i < 3; ++i) renderer().render(scene, mouseAt(600.0f, 20.0f, i == 1), draw);
  EXPECT_TRUE(renderer().render(scene) == before);
  // And between interactive frames, a headless one is still the same.
  renderer().render(scene, mouseAt(500.0f, 100.0f), draw);
  EXPECT_TRUE(renderer().render(scene) == before);
}

TEST(RendererHook, DrawUiRunsInsideTheRenderersImGuiFrame) {
  bool ran = false;
  ImVec2 display;
  renderer().render(sceneWithHud(), render::UiInput{}, [&] {
    ran = true;
    display = ImGui::GetIO().DisplaySize;
  });
  EXPECT_TRUE(ran);
  EXPECT_EQ(display.x, 640.0f);
  EXPECT_EQ(display.y, 480.0f);
}

TEST(RendererHook, ClicksReachWidgets) {
  const render::Scene scene = sceneWithHud();
  int clicks = 0;
  const auto draw = [&] {
    ImGui::SetNextWindowPos(ImVec2(300, 200));
    ImGui::SetNextWindowSize(ImVec2(120, 60));
    ImGui::Begin("clicks", nullptr, ImGuiWindowFlags_NoDecoration);
    if (ImGui::Button("press", ImVec2(100, 30))) ++clicks;
    ImGui::End();
  };
  // Settle, press, release over the button (at about (310..410, 208..238)).
  renderer().render(scene, mouseAt(350, 220), draw);
  renderer().render(scene, mouseAt(350, 220), draw);
  renderer().render(scene, mouseAt(350, 220, true), draw);
  renderer().render(scene, mouseAt(350, 220, false), draw);
  EXPECT_EQ(clicks, 1);
  // A press and release outside does not count.
  renderer().render(scene, mouseAt(50, 400, true), draw);
  renderer().render(scene, mouseAt(50, 400, false), draw);
  EXPECT_EQ(clicks, 1);
}

TEST(RendererHook, TextAndKeysReachTextFields) {
  const render::Scene scene = sceneWithHud();
  char buffer[32] = "";
  bool focus = true;
  const auto draw = [&] {
    ImGui::SetNextWindowPos(ImVec2(300, 200));
    ImGui::Begin("typing", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize);
    if (focus) ImGui::SetKeyboardFocusHere();
    focus = false;
    ImGui::InputText("##field", buffer, sizeof buffer);
    ImGui::End();
  };
  renderer().render(scene, render::UiInput{}, draw);
  renderer().render(scene, render::UiInput{}, draw);
  render::UiInput typed;
  typed.text = "6000";
  renderer().render(scene, typed, draw);
  EXPECT_STREQ(buffer, "6000");
  render::UiInput backspace;
  backspace.setKeyDown(render::UiKey::Backspace, true);
  renderer().render(scene, backspace, draw);
  renderer().render(scene, render::UiInput{}, draw);
  EXPECT_STREQ(buffer, "600");
}

TEST(ControlPanel, IsDrawnOnlyInsideItsRectangleAndOpensWithAClick) {
  Viewer v(paper(), [] {
    ViewerOptions o;
    o.playing = false;
    o.figure.widthPx = 640;
    o.figure.heightPx = 480;
    return o;
  }());
  v.jumpTo(6000.0);
  const render::Scene scene = v.scene();
  const render::Image headless = renderer().render(scene);

  // A fresh ImGui state for the panel: a renderer of its own.
  render::FigureRenderer r(640, 480);
  ControlPanel panel;  // collapsed: a small tab at the top right
  FrameStats stats;
  const std::function<void()> draw = [&] { panel.draw(v, stats); };
  const render::UiInput away;  // pointer outside
  r.render(scene, away, draw);
  r.render(scene, away, draw);
  const render::Image tab = r.render(scene, away, draw);
  const PanelRect small = panel.rect();
  ASSERT_TRUE(small.visible);
  EXPECT_GT(small.x, 640.0f - 150.0f);  // in the top-right corner
  EXPECT_LT(small.y, 10.0f);
  EXPECT_LT(small.height, 30.0f);
  size_t outside = 0;
  EXPECT_GT(differingInside(tab, headless, small, 1.0f, &outside),
            0.3 * small.width * small.height);
  EXPECT_EQ(outside, 0u);

  // Click the tab: the panel opens below it, wider and taller, still in the top-right corner.
  const float cx = small.x + small.width / 2, cy = small.y + small.height / 2;
  r.render(scene, mouseAt(cx, cy, true), draw);
  r.render(scene, mouseAt(cx, cy, false), draw);
  for (int i = 0; i < 2; ++i) r.render(scene, away, draw);
  const render::Image open = r.render(scene, away, draw);
  const PanelRect big = panel.rect();
  EXPECT_GT(big.width, small.width * 1.5f);
  EXPECT_GT(big.height, 150.0f);
  EXPECT_NEAR(big.x + big.width, small.x + small.width, 1.0f);
  EXPECT_GT(differingInside(open, headless, big, 1.0f, &outside), 0.3 * big.width * big.height);
  EXPECT_EQ(outside, 0u);
  EXPECT_TRUE(panel.takeCommands().empty());
}

TEST(ControlPanel, ButtonsQueueCommandsAndTheTimeFieldJumps) {
  Viewer v(paper());
  render::FigureRenderer r(640, 480);
  ControlPanel panel(false);
  FrameStats stats;
  const std::function<void()> draw = [&] { panel.draw(v, stats); };
  const render::Scene scene = v.scene();
  for (int i = 0; i < 3; ++i) r.render(scene, render::UiInput{}, draw);
  const PanelRect p = panel.rect();
  // Scan down the panel's left edge for the Pause button: the click queues TogglePlay. The
  // button's place follows from the font; find it by clicking rows until a command comes.
  std::vector<Command> got;
  // Below the "Controls" header (a click there would collapse the panel).
  for (float y = p.y + 2.0f * r.fontPx(); y < p.y + p.height && got.empty(); y += 4) {
    const float x = p.x + 20;
    r.render(scene, mouseAt(x, y), draw);
    r.render(scene, mouseAt(x, y, true), draw);
    r.render(scene, mouseAt(x, y, false), draw);
    got = panel.takeCommands();
  }
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], Command::TogglePlay);
}

/// Clicks (press, release) at points down a column of the open panel, from `y0` (px; 0 = just
/// below its header), until `changed()` says the click did something; returns that y, or -1.
float clickDownTheColumn(render::FigureRenderer& r, const render::Scene& scene,
                         const std::function<void()>& draw, const PanelRect& p, float x,
                         const std::function<bool()>& changed, float y0 = 0.0f) {
  for (float y = std::max(y0, p.y + 2.0f * r.fontPx()); y < p.y + p.height; y += 3) {
    r.render(scene, mouseAt(x, y), draw);
    r.render(scene, mouseAt(x, y, true), draw);
    r.render(scene, mouseAt(x, y, false), draw);
    if (changed()) return y;
  }
  return -1.0f;
}

TEST(ControlPanel, TheKSliderSetsTheDraggedValueAndReplans) {
  Viewer v(paper(), [] {
    ViewerOptions o;
    o.playing = false;
    return o;
  }());
  render::FigureRenderer r(640, 480);
  ControlPanel panel(false);
  FrameStats stats;
  const std::function<void()> draw = [&] { panel.draw(v, stats); };
  const render::Scene scene = v.scene();
  for (int i = 0; i < 3; ++i) r.render(scene, render::UiInput{}, draw);
  const PanelRect p = panel.rect();
  const float x = p.x + 0.6f * p.width;  // near the right end of the sliders
  // The time slider is above k: find it (a click there jumps), then go on below it.
  const float timeRow =
      clickDownTheColumn(r, scene, draw, p, x, [&] { return v.world().time() > 0.0; });
  ASSERT_GT(timeRow, 0.0f);
  v.jumpTo(2000.0);
  const double k0 = v.world().k();
  const auto kChanged = [&] {
    if (v.world().time() != 2000.0) v.jumpTo(2000.0);  // the time slider's lower rows (k kept)
    return v.world().k() != k0;
  };
  ASSERT_GT(clickDownTheColumn(r, scene, draw, p, x, kChanged, timeRow + 3.0f), 0.0f);
  EXPECT_GT(v.world().k(), 0.6);  // the clicked value, not the old one again
  EXPECT_LT(v.world().k(), 1.0);
  // Still shown as set a frame later (not snapped back), and replanned for at the next step.
  r.render(scene, render::UiInput{}, draw);
  const double k = v.world().k();
  v.stepOnce();
  EXPECT_EQ(v.world().recording().replans.back().reason, sim::ReplanReason::WeightChanged);
  EXPECT_DOUBLE_EQ(v.world().k(), k);
}

TEST(ControlPanel, ReleasingTheTimeSliderJumpsThere) {
  Viewer v(paper(), [] {
    ViewerOptions o;
    o.playing = false;
    return o;
  }());
  render::FigureRenderer r(640, 480);
  ControlPanel panel(false);
  FrameStats stats;
  const std::function<void()> draw = [&] { panel.draw(v, stats); };
  const render::Scene scene = v.scene();
  for (int i = 0; i < 3; ++i) r.render(scene, render::UiInput{}, draw);
  const PanelRect p = panel.rect();
  // The first slider is speed (no jump); the time slider is the first to move the world.
  ASSERT_GT(clickDownTheColumn(r, scene, draw, p, p.x + 0.5f * p.width,
                               [&] { return v.world().time() > 0.0; }),
            0.0f);
  const double t = v.world().time();
  EXPECT_GT(t, 0.2 * paper().sim.timeLimit);  // about the middle of 0..time limit, or the end
  // It is a jump: the same world as jumping there directly.
  Viewer direct(paper());
  direct.jumpTo(t);
  EXPECT_EQ(v.world().stateHash(), direct.world().stateHash());
}

}  // namespace
}  // namespace uav::viewer

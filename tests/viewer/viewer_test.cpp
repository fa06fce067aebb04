// The viewer's state machine without a window: real-time stepping, speed, pause, step, restart,
// jump to a time, the k slider, layers, HUD, key shortcuts, and save PNG (OSMesa only).
#include "viewer/viewer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "figure/mission_scene.h"
#include "render/figure_renderer.h"
#include "render/png_reader.h"
#include "scenario/scenario.h"

namespace uav::viewer {
namespace {

const sim::Scenario& paper() {
  static const sim::Scenario s = sim::loadScenario("scenarios/paper-fig4.json");
  return s;
}

ViewerOptions at(double speed, bool playing = true) {
  ViewerOptions o;
  o.speed = speed;
  o.playing = playing;
  return o;
}

/// A world stepped the way `uavsim render --at T` steps it.
uint64_t hashOfRenderAt(double t) {
  sim::World w(paper());
  while (!w.done() && w.time() < t - 1e-9) w.step();
  return w.stateHash();
}

TEST(Viewer, StartsAtTimeZeroPlayingAtTheDefaultSpeed) {
  Viewer v(paper());
  EXPECT_EQ(v.world().time(), 0.0);
  EXPECT_TRUE(v.playing());
  EXPECT_EQ(v.speed(), kDefaultSpeed);
  // The paper mission (about 38,000 s) plays in about 40 s.
  EXPECT_NEAR(38000.0 / v.speed(), 40.0, 5.0);
}

TEST(Viewer, PlayingAdvancesTheWorldBySpeedTimesRealTime) {
  const double dt = paper().sim.dt;  // 4 s
  // 25 ticks of 40 ms at 100 s/s: 100 simulated seconds, 25 whole steps.
  Viewer v(paper(), at(100.0));
  int steps = 0;
  for (int i = 0; i < 25; ++i) steps += v.tick(0.04);
  EXPECT_EQ(steps, 25);
  EXPECT_NEAR(v.world().time(), 100.0, 1e-9);

  // Speeds that do not divide into whole steps: time owed carries over, so after N ticks the
  // world is within one step behind speed * N * dt, never ahead.
  for (double speed : {10.0, 333.0, 1000.0, 5000.0}) {
    Viewer w(paper(), at(speed));
    const int n = 60;
    const double tick = 1.0 / 60.0;
    for (int i = 0; i < n; ++i) w.tick(tick);
    const double expected = speed * n * tick;
    EXPECT_LE(w.world().time(), expected + 1e-6) << speed;
    EXPECT_GT(w.world().time(), expected - dt - 1e-6) << speed;
  }
}

TEST(Viewer, ATickAdvancesAtMostAQuarterSecondOfRealTime) {
  Viewer v(paper(), at(1000.0));
  v.tick(10.0);  // a stall of 10 s
  EXPECT_NEAR(v.world().time(), 1000.0 * kMaxTickSeconds, paper().sim.dt);
}

TEST(Viewer, PausedTicksDoNothingAndPlayResumes) {
  Viewer v(paper(), at(1000.0, false));
  EXPECT_FALSE(v.playing());
  EXPECT_EQ(v.tick(0.1), 0);
  EXPECT_EQ(v.world().time(), 0.0);
  v.togglePlay();
  EXPECT_TRUE(v.playing());
  EXPECT_GT(v.tick(0.1), 0);
  v.togglePlay();
  const double t = v.world().time();
  v.tick(0.1);
  EXPECT_EQ(v.world().time(), t);
}

TEST(Viewer, SpeedIsClampedToTheSliderRange) {
  Viewer v(paper());
  v.setSpeed(1.0);
  EXPECT_EQ(v.speed(), kMinSpeed);
  v.setSpeed(1e9);
  EXPECT_EQ(v.speed(), kMaxSpeed);
  v.setSpeed(250.0);
  EXPECT_EQ(v.speed(), 250.0);
  v.setSpeed(NAN);
  EXPECT_EQ(v.speed(), kDefaultSpeed);
}

TEST(Viewer, StepOnceTakesOneStepAndPauses) {
  Viewer v(paper());
  v.stepOnce();
  EXPECT_FALSE(v.playing());
  EXPECT_EQ(v.world().steps(), 1u);
  EXPECT_EQ(v.world().time(), paper().sim.dt);
  v.stepOnce();
  EXPECT_EQ(v.world().time(), 2 * paper().sim.dt);
}

TEST(Viewer, RestartReturnsToTimeZeroAndKeepsTheSettings) {
  Viewer v(paper(), at(500.0));
  v.setLayerShown(figure::Layer::Voronoi, false);
  for (int i = 0; i < 20; ++i) v.tick(0.1);
  ASSERT_GT(v.world().time(), 0.0);
  v.restart();
  EXPECT_EQ(v.world().time(), 0.0);
  EXPECT_EQ(v.world().steps(), 0u);
  EXPECT_EQ(v.world().stateHash(), sim::World(paper()).stateHash());
  EXPECT_EQ(v.speed(), 500.0);
  EXPECT_TRUE(v.playing());
  EXPECT_FALSE(v.layerShown(figure::Layer::Voronoi));
}

TEST(Viewer, JumpToTimeIsDeterministic) {
  Viewer v(paper());
  EXPECT_EQ(v.jumpTo(6000.0), 6000.0);
  const uint64_t first = v.world().stateHash();
  // Whatever happened in between (playing, an operator's k), the same T gives the same world,
  // and the one `uavsim render --at T` draws.
  for (int i = 0; i < 10; ++i) v.tick(0.1);
  v.setWeight(0.9);
  v.stepOnce();
  EXPECT_EQ(v.jumpTo(6000.0), 6000.0);
  EXPECT_EQ(v.world().stateHash(), first);
  EXPECT_EQ(first, hashOfRenderAt(6000.0));
  EXPECT_EQ(Viewer(paper()).jumpTo(6000.0), 6000.0);
  // Backwards too.
  v.jumpTo(20000.0);
  v.jumpTo(6000.0);
  EXPECT_EQ(v.world().stateHash(), first);
  // A time between steps ends on the first step at or after it.
  EXPECT_EQ(v.jumpTo(6001.0), 6004.0);
  // Past the end: the end.
  const double end = v.jumpTo(1e9);
  EXPECT_TRUE(v.world().done());
  EXPECT_LT(end, paper().sim.timeLimit + paper().sim.dt);
}

TEST(Viewer, KSliderReplansWithReasonWeightChanged) {
  Viewer v(paper(), at(1000.0, false));
  v.jumpTo(2000.0);
  const size_t before = v.world().recording().replans.size();
  EXPECT_NE(v.world().k(), 0.9);
  v.setWeight(0.9);
  v.stepOnce();
  const auto& replans = v.world().recording().replans;
  ASSERT_EQ(replans.size(), before + 1);
  EXPECT_EQ(replans.back().reason, sim::ReplanReason::WeightChanged);
  EXPECT_DOUBLE_EQ(v.world().k(), 0.9);
  // Restart forgets the operator's k: the scenario's applies again.
  v.restart();
  EXPECT_DOUBLE_EQ(v.world().k(), paper().planner.k);
}

TEST(Viewer, PausesAtTheEndAndPlayStartsAgain) {
  Viewer v(paper(), at(kMaxSpeed));
  v.jumpTo(1e9);
  ASSERT_TRUE(v.world().done());
  v.tick(0.1);
  EXPECT_FALSE(v.playing());
  v.play();
  EXPECT_TRUE(v.playing());
  EXPECT_EQ(v.world().time(), 0.0);
}

TEST(Viewer, LayersAndHudChangeTheScene) {
  Viewer v(paper(), at(1000.0, false));
  v.jumpTo(6000.0);
  const render::Scene all = v.scene();
  EXPECT_TRUE(all.hud.show);
  v.setLayerShown(figure::Layer::Voronoi, false);
  v.setLayerShown(figure::Layer::Circles, false);
  v.setHud(false);
  const render::Scene fewer = v.scene();
  EXPECT_TRUE(fewer.circles.empty());
  EXPECT_LT(fewer.polylines.size(), all.polylines.size());
  EXPECT_FALSE(fewer.hud.show);
  // The scene is the headless one for the same options.
  figure::FigureOptions o;
  o.hidden = {figure::Layer::Voronoi, figure::Layer::Circles};
  o.hud = false;
  const render::Scene headless = figure::missionScene(v.world(), o);
  EXPECT_EQ(headless.polylines.size(), fewer.polylines.size());
  EXPECT_EQ(headless.markers.size(), fewer.markers.size());
  EXPECT_EQ(headless.legend.entries.size(), fewer.legend.entries.size());
  v.setLayerShown(figure::Layer::Voronoi, true);
  EXPECT_TRUE(v.layerShown(figure::Layer::Voronoi));
}

TEST(Viewer, SavePngWritesTheHeadlessFrame) {
  const auto dir = std::filesystem::temp_directory_path() / "uavsim-viewer-test-save";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  ViewerOptions o = at(1000.0, false);
  o.saveDir = dir.string();
  o.figure.widthPx = 320;
  o.figure.heightPx = 240;
  Viewer v(paper(), o);
  v.jumpTo(6000.0);
  render::FigureRenderer renderer(320, 240);
  const auto path = v.savePng(renderer);
  ASSERT_TRUE(path.has_value()) << v.lastMessage();
  EXPECT_EQ(std::filesystem::path(*path).filename(), "paper-fig4-t006000.png");
  EXPECT_NE(v.lastMessage().find(*path), std::string::npos);
  const render::Image saved = render::readPng(*path);  // throws naming the file
  EXPECT_TRUE(saved == renderer.render(figure::missionScene(v.world(), o.figure)));

  ViewerOptions bad = o;
  bad.saveDir = (dir / "missing" / "deeper").string();
  Viewer w(paper(), bad);
  EXPECT_FALSE(w.savePng(renderer).has_value());
  EXPECT_NE(w.lastMessage().find("not saved"), std::string::npos);
}

TEST(Viewer, KeyShortcuts) {
  render::UiInput in;
  in.keysPressed = {render::UiKey::Space, render::UiKey::RightArrow, render::UiKey::Escape};
  in.text = "rsqpx";
  const std::vector<Command> expected = {Command::TogglePlay, Command::Step,    Command::Quit,
                                         Command::Restart,    Command::SavePng, Command::Quit,
                                         Command::TogglePanel};
  EXPECT_EQ(shortcutsFor(in), expected);
  in.ctrl = true;  // Ctrl+S is not "save" (it belongs to a text field, if any)
  EXPECT_TRUE(shortcutsFor(in).empty());

  Viewer v(paper(), at(1000.0, true));
  v.apply(Command::TogglePlay, nullptr);
  EXPECT_FALSE(v.playing());
  v.apply(Command::Step, nullptr);
  EXPECT_EQ(v.world().steps(), 1u);
  v.apply(Command::Restart, nullptr);
  EXPECT_EQ(v.world().steps(), 0u);
  v.apply(Command::SavePng, nullptr);  // no renderer: nothing
  EXPECT_TRUE(v.lastMessage().empty());
  EXPECT_FALSE(v.quitRequested());
  v.apply(Command::Quit, nullptr);
  EXPECT_TRUE(v.quitRequested());
}

}  // namespace
}  // namespace uav::viewer

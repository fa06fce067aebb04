// The viewer on a team's scenario, headless (OSMesa only): the team's world stepped like a lone
// UAV's, its figure the one `uavsim render` draws, "show one" drawing one UAV alone, "follow"
// keeping the view centred on a UAV, and the panel's row per UAV with its check boxes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "figure/team_scene.h"
#include "mouse_input.h"
#include "render/figure_renderer.h"
#include "render/png_reader.h"
#include "scenario/scenario.h"
#include "team/team_world.h"
#include "viewer/control_panel.h"
#include "viewer/viewer.h"

namespace uav::viewer {
namespace {

/// Three UAVs against six targets on the paper's field: at 9000 s all three are flying.
const sim::Scenario& three() {
  static const sim::Scenario s = sim::loadScenario("scenarios/team-paper-three-uavs.json");
  return s;
}

/// Four UAVs.
const sim::Scenario& four() {
  static const sim::Scenario s = sim::loadScenario("scenarios/team-crossing-routes.json");
  return s;
}

ViewerOptions paused(int width = 640, int height = 480) {
  ViewerOptions o;
  o.playing = false;
  o.figure.widthPx = width;
  o.figure.heightPx = height;
  return o;
}

/// A team's world stepped the way `uavsim render --at T` steps it.
team::TeamWorld renderedAt(const sim::Scenario& s, double t) {
  team::TeamWorld w(s);
  while (!w.done() && w.time() < t - 1e-9) w.step();
  return w;
}

bool hasColour(const render::Image& image, int x, int y, render::Color c) {
  const std::uint8_t* p = image.pixel(x, y);
  const auto byte = [](float v) { return static_cast<int>(std::lround(v * 255.0f)); };
  return p[0] == byte(c.r) && p[1] == byte(c.g) && p[2] == byte(c.b);
}

/// Pixels of exactly colour `c` in the image, or in the rectangle `r` of it.
size_t pixelsOf(const render::Image& image, render::Color c, const PanelRect* r = nullptr) {
  size_t n = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (r != nullptr && (x < r->x || x >= r->x + r->width || y < r->y || y >= r->y + r->height))
        continue;
      n += hasColour(image, x, y, c) ? 1 : 0;
    }
  }
  return n;
}

/// Pixels of exactly colour `c` within `radius` px of (cx, cy).
size_t pixelsNear(const render::Image& image, render::Color c, double cx, double cy,
                  double radius) {
  size_t n = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (std::hypot(x + 0.5 - cx, y + 0.5 - cy) > radius) continue;
      n += hasColour(image, x, y, c) ? 1 : 0;
    }
  }
  return n;
}

TEST(TeamViewer, OpensATeamsScenarioAndStepsItsWorld) {
  Viewer v(three(), paused());
  ASSERT_TRUE(v.isTeam());
  EXPECT_THROW(v.world(), std::logic_error);  // the lone UAV's world: there is none
  EXPECT_EQ(v.teamWorld().uavs().size(), 3u);
  EXPECT_EQ(v.time(), 0.0);
  EXPECT_FALSE(v.playing());
  EXPECT_EQ(v.tick(0.1), 0);  // paused

  v.stepOnce();
  EXPECT_EQ(v.teamWorld().steps(), 1u);
  EXPECT_EQ(v.time(), three().sim.dt);

  // Playing: speed x real time, in whole steps.
  v.setSpeed(100.0);
  v.play();
  int steps = 0;
  for (int i = 0; i < 25; ++i) steps += v.tick(0.04);
  EXPECT_EQ(steps, 25);
  EXPECT_NEAR(v.time(), 104.0, 1e-9);

  // A jump is the world `render --at` draws, whatever happened before; restart is a new world.
  EXPECT_EQ(v.jumpTo(9000.0), 9000.0);
  EXPECT_EQ(v.teamWorld().stateHash(), renderedAt(three(), 9000.0).stateHash());
  v.restart();
  EXPECT_EQ(v.time(), 0.0);
  EXPECT_EQ(v.teamWorld().stateHash(), team::TeamWorld(three()).stateHash());
  // The team's world takes no k: the operator's is ignored.
  v.setWeight(0.9);
  v.stepOnce();
  EXPECT_EQ(v.teamWorld().stateHash(), renderedAt(three(), three().sim.dt).stateHash());

  // To the end, where it pauses; play starts again from t = 0.
  v.jumpTo(1e9);
  EXPECT_TRUE(v.done());
  v.play();
  EXPECT_EQ(v.time(), 0.0);
  EXPECT_THROW(Viewer(sim::loadScenario("scenarios/paper-fig4.json")).teamWorld(),
               std::logic_error);
}

TEST(TeamViewer, ItsFrameIsTheTeamFigureOfRender) {
  Viewer v(three(), paused());
  v.jumpTo(9000.0);
  render::FigureRenderer r(640, 480);
  const render::Image viewed = r.render(v.scene());
  figure::FigureOptions o;
  o.widthPx = 640;
  o.heightPx = 480;
  const render::Image rendered = r.render(figure::teamScene(renderedAt(three(), 9000.0), o));
  EXPECT_TRUE(viewed == rendered);
  // The figure draws every UAV in its colour.
  for (size_t u = 0; u < 3; ++u) EXPECT_GT(pixelsOf(viewed, figure::teamUavColor(u)), 200u) << u;
  // Layers and HUD as for a lone UAV.
  v.setLayerShown(figure::Layer::Voronoi, false);
  v.setHud(false);
  o.hidden = {figure::Layer::Voronoi};
  o.hud = false;
  EXPECT_TRUE(r.render(v.scene()) == r.render(figure::teamScene(v.teamWorld(), o)));
}

TEST(TeamViewer, ShowOneDrawsThatUavAlone) {
  Viewer v(three(), paused());
  v.jumpTo(9000.0);
  render::FigureRenderer r(640, 480);
  const render::Image all = r.render(v.scene());
  for (size_t shown = 0; shown < 3; ++shown) {
    v.setOnlyUav(shown);
    ASSERT_EQ(v.onlyUav(), shown);
    const render::Scene scene = v.scene();
    const render::Image one = r.render(scene);
    for (size_t u = 0; u < 3; ++u) {
      const render::Color c = figure::teamUavColor(u);
      const size_t withAll = pixelsOf(all, c), alone = pixelsOf(one, c);
      EXPECT_GT(withAll, 200u) << u;  // present without the option
      if (u == shown) {
        EXPECT_GT(alone, 200u) << u;
      } else {
        EXPECT_EQ(alone, 0u) << "UAV " << u << " drawn when showing " << shown;
      }
    }
    // Its legend row alone, its HUD row alone, and the title says whom it shows.
    size_t uavRows = 0;
    for (const render::LegendEntry& e : scene.legend.entries)
      uavRows += e.label.rfind("UAV-", 0) == 0 ? 1 : 0;
    EXPECT_EQ(uavRows, 1u);
    EXPECT_NE(scene.title.find(three().uavs[shown].id + " of a team of 3"), std::string::npos)
        << scene.title;
  }
  // "All" again: the figure of render.
  v.setOnlyUav(std::nullopt);
  EXPECT_TRUE(r.render(v.scene()) == all);
  // An index past the team is ignored, and kept across a restart and a jump.
  v.setOnlyUav(1);
  v.setOnlyUav(7);
  EXPECT_EQ(v.onlyUav(), 1u);
  v.restart();
  v.jumpTo(9000.0);
  EXPECT_EQ(v.onlyUav(), 1u);
  EXPECT_EQ(pixelsOf(r.render(v.scene()), figure::teamUavColor(0)), 0u);
}

TEST(TeamViewer, FollowKeepsTheViewCentredOnTheUav) {
  Viewer v(three(), paused());
  v.jumpTo(9000.0);
  render::FigureRenderer r(640, 480);
  const size_t u = 1;  // UAV-2, in the field's west at 9000 s, far from its centre
  const render::Color c = figure::teamUavColor(u);
  const auto plotCentre = [&](const render::Scene& s, double& x, double& y) {
    const render::PixelRect& a = r.layoutFor(s).plotArea;
    x = 0.5 * (a.x0 + a.x1);
    y = 0.5 * (a.y0 + a.y1);
  };
  const auto uavPixel = [&](const render::Scene& s, double& x, double& y) {
    const planner::Vec2 p = v.teamWorld().uavs()[u].flight.position;
    r.layoutFor(s).transform.toPixel(p.x(), p.y(), x, y);
  };

  // Not following: the UAV is far from the plot's centre, and its colour is not there.
  double cx = 0, cy = 0, ux = 0, uy = 0;
  const render::Scene whole = v.scene();
  plotCentre(whole, cx, cy);
  uavPixel(whole, ux, uy);
  ASSERT_GT(std::hypot(ux - cx, uy - cy), 60.0);
  EXPECT_LT(pixelsNear(r.render(whole), c, cx, cy, 8.0), 10u);

  v.setFollow(u);
  ASSERT_EQ(v.follow(), u);
  for (int moment = 0; moment < 3; ++moment) {
    const render::Scene s = v.scene();
    plotCentre(s, cx, cy);
    uavPixel(s, ux, uy);
    EXPECT_NEAR(ux, cx, 2.0) << "at " << v.time() << " s";
    EXPECT_NEAR(uy, cy, 2.0) << "at " << v.time() << " s";
    // And there it is drawn: its aircraft marker's fill in its colour at the centre.
    EXPECT_GT(pixelsNear(r.render(s), c, cx, cy, 8.0), 40u) << "at " << v.time() << " s";
    // Zoomed in by followZoom(): half the battlefield's width at the default 2.
    const planner::Rect& b = v.teamWorld().planner().field().battlefield;
    EXPECT_NEAR(s.view.xMaxKm - s.view.xMinKm, (b.max.x() - b.min.x()) / v.followZoom(), 1e-6);
    for (int i = 0; i < 150; ++i) v.stepOnce();  // 600 s on: it has moved, the view with it
  }
  v.setFollowZoom(100.0);
  EXPECT_EQ(v.followZoom(), kMaxFollowZoom);
  v.setFollowZoom(0.1);
  EXPECT_EQ(v.followZoom(), kMinFollowZoom);

  // Following none: the battlefield again, the figure of render.
  v.setFollow(std::nullopt);
  figure::FigureOptions o;
  o.widthPx = 640;
  o.heightPx = 480;
  EXPECT_TRUE(r.render(v.scene()) == r.render(figure::teamScene(v.teamWorld(), o)));
  // A lone UAV's viewer has no team to follow: its scene is unchanged.
  Viewer lone(sim::loadScenario("scenarios/paper-fig4.json"), paused());
  lone.setFollow(0);
  lone.setOnlyUav(0);
  EXPECT_FALSE(lone.follow().has_value());
  EXPECT_FALSE(lone.onlyUav().has_value());
}

TEST(TeamViewer, SavePngWritesTheFigureAsShown) {
  const auto dir = std::filesystem::temp_directory_path() / "uavsim-team-viewer-test-save";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  ViewerOptions o = paused(320, 240);
  o.saveDir = dir.string();
  o.onlyUav = 2;  // as --only-uav UAV-3 gives it
  o.follow = 2;
  Viewer v(three(), o);
  EXPECT_EQ(v.onlyUav(), 2u);
  EXPECT_EQ(v.follow(), 2u);
  v.jumpTo(9000.0);
  render::FigureRenderer r(320, 240);
  const auto path = v.savePng(r);
  ASSERT_TRUE(path.has_value()) << v.lastMessage();
  EXPECT_EQ(std::filesystem::path(*path).filename(), "team-paper-three-uavs-t009000.png");
  const render::Image saved = render::readPng(*path);
  EXPECT_TRUE(saved == r.render(v.scene()));
  EXPECT_FALSE(saved == r.render(figure::teamScene(v.teamWorld(), o.figure)));
  EXPECT_EQ(pixelsOf(saved, figure::teamUavColor(0)), 0u);
}

/// Renders the panel's frames until ImGui has laid it out.
struct PanelFixture {
  explicit PanelFixture(Viewer& viewer) : v(viewer) {
    for (int i = 0; i < 3; ++i) frame();
  }
  render::Image frame(const render::UiInput& in = {}) { return r.render(v.scene(), in, draw); }
  /// A click (press, release) at the centre of `rect`, then a frame to show it.
  void click(const PanelRect& rect) {
    const float x = rect.x + 0.5f * rect.width, y = rect.y + 0.5f * rect.height;
    frame(testing::mouseAt(x, y, false));
    frame(testing::mouseAt(x, y, true));
    frame(testing::mouseAt(x, y, false));
    frame();
  }

  Viewer& v;
  render::FigureRenderer r{640, 480};
  ControlPanel panel{false};  // open
  FrameStats stats;
  std::function<void()> draw = [this] { panel.draw(v, stats); };
};

TEST(TeamControlPanel, ListsEveryUavInItsColour) {
  Viewer v(four(), paused());
  v.jumpTo(3000.0);
  // The UAVs' own drawing off: any UAV colour in the frame is the panel's.
  for (figure::Layer l : {figure::Layer::Flown, figure::Layer::Planned, figure::Layer::Uav,
                          figure::Layer::Targets, figure::Layer::Legend})
    v.setLayerShown(l, false);
  PanelFixture f(v);
  const render::Image image = f.frame();
  const render::Image headless = f.r.render(v.scene());
  const PanelRect& p = f.panel.rect();
  ASSERT_TRUE(p.visible);
  const std::vector<UavRowRect>& rows = f.panel.uavRows();
  ASSERT_EQ(rows.size(), 4u);
  for (size_t u = 0; u < rows.size(); ++u) {
    const render::Color c = figure::teamUavColor(u);
    EXPECT_EQ(pixelsOf(headless, c), 0u) << u;
    const PanelRect& row = rows[u].row;
    // One below the other, inside the panel.
    EXPECT_GE(row.x, p.x);
    EXPECT_LE(row.x + row.width, p.x + p.width + 1.0f);
    EXPECT_LE(row.y + row.height, p.y + p.height);
    if (u > 0) {
      EXPECT_GE(row.y, rows[u - 1].row.y + rows[u - 1].row.height - 1.0f) << u;
    }
    // Its swatch and id in its colour, in its row; no other UAV's colour there.
    EXPECT_GT(pixelsOf(image, c, &row), 50u) << u;
    for (size_t o = 0; o < rows.size(); ++o) {
      if (o != u) {
        EXPECT_EQ(pixelsOf(image, figure::teamUavColor(o), &row), 0u) << u << o;
      }
    }
    // Its check boxes in its row, at its right.
    EXPECT_GT(rows[u].follow.x, row.x + 0.5f * row.width);
    EXPECT_LT(rows[u].follow.x + rows[u].follow.width, rows[u].only.x);
    EXPECT_NEAR(rows[u].follow.y, rows[u].only.y, 1.0f);
  }
  // The panel fits the window, beside the plot's left half.
  EXPECT_LT(p.height, 480.0f);
  EXPECT_GT(p.x, 0.3f * 640.0f);
}

TEST(TeamControlPanel, FollowAndOnlyCheckBoxesPickOneUav) {
  Viewer v(three(), paused());
  v.jumpTo(9000.0);
  PanelFixture f(v);
  ASSERT_EQ(f.panel.uavRows().size(), 3u);
  EXPECT_FALSE(v.follow().has_value());
  f.click(f.panel.uavRows()[2].follow);
  EXPECT_EQ(v.follow(), 2u);
  f.click(f.panel.uavRows()[0].follow);  // one at a time
  EXPECT_EQ(v.follow(), 0u);
  f.click(f.panel.uavRows()[0].follow);  // unchecked: none
  EXPECT_FALSE(v.follow().has_value());

  f.click(f.panel.uavRows()[1].only);
  EXPECT_EQ(v.onlyUav(), 1u);
  EXPECT_FALSE(v.follow().has_value());  // the other choice is its own
  // What the frame shows follows the panel: UAV-1's and UAV-3's colours gone from the plot.
  const render::Image shown = f.r.render(v.scene());
  EXPECT_EQ(pixelsOf(shown, figure::teamUavColor(0)), 0u);
  EXPECT_EQ(pixelsOf(shown, figure::teamUavColor(2)), 0u);
  EXPECT_GT(pixelsOf(shown, figure::teamUavColor(1)), 200u);
  f.click(f.panel.uavRows()[1].only);
  EXPECT_FALSE(v.onlyUav().has_value());
  EXPECT_TRUE(f.panel.takeCommands().empty());
  // A lone UAV's panel has no rows.
  Viewer lone(sim::loadScenario("scenarios/paper-fig4.json"), paused());
  PanelFixture g(lone);
  EXPECT_TRUE(g.panel.uavRows().empty());
}

}  // namespace
}  // namespace uav::viewer

// Mission figures as behaviour, not images: what the scene holds, where the red track is drawn,
// frame sizes, byte-identical output.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "figure/mission_scene.h"
#include "figure/overlay_placement.h"
#include "figure/run_renderer.h"
#include "mission_fixture.h"
#include "render/figure_renderer.h"
#include "render/png_reader.h"
#include "render/png_writer.h"

namespace uav::figure {
namespace {

namespace pal = render::palette;

render::FigureRenderer& renderer() {
  static render::FigureRenderer r(512, 512);
  return r;
}

std::filesystem::path freshDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("uavsim-figure-test-" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

std::string fileBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

size_t countPolylines(const render::Scene& s, render::Color color, float width) {
  size_t n = 0;
  for (const render::Polyline& p : s.polylines)
    n += (p.color == color && p.widthPx == width) ? 1 : 0;
  return n;
}

TEST(MissionScene, HoldsEveryElementOfThePaperFigure) {
  const sim::World w = testing::finishedWorld("scenarios/paper-fig4.json");
  const render::Scene s = missionScene(w, FigureOptions{});
  const planner::ThreatField& f = w.threats();
  size_t withRange = 0;
  for (const planner::SamSite& sam : f.sams) withRange += sam.range > 0 ? 1 : 0;
  EXPECT_EQ(s.circles.size(), f.radars.size() + withRange);
  EXPECT_EQ(countPolylines(s, pal::voronoiEdge, pal::voronoiEdgeWidthPx) +
                countPolylines(s, pal::lethalVoronoiEdge, pal::lethalVoronoiEdgeWidthPx),
            w.planner().roadmap().edges.size());
  EXPECT_GE(countPolylines(s, pal::initialTrack, pal::plannedWidthPx), 3u)
      << "one initial plan per leg";
  EXPECT_GE(countPolylines(s, pal::replannedTrack, pal::plannedWidthPx), 3u)
      << "each target moved once";
  EXPECT_GE(countPolylines(s, pal::initialTrack, pal::flownWidthPx), 1u);
  EXPECT_GE(countPolylines(s, pal::replannedTrack, pal::flownWidthPx), 1u);
  EXPECT_EQ(countPolylines(s, pal::targetMove, pal::targetMoveWidthPx), w.recording().moves.size());
  size_t diamonds = 0, stars = 0, aircraft = 0;
  for (const render::Marker& m : s.markers) {
    diamonds += m.shape == render::MarkerShape::Diamond ? 1 : 0;
    stars += m.shape == render::MarkerShape::Star ? 1 : 0;
    aircraft += m.shape == render::MarkerShape::Aircraft ? 1 : 0;
  }
  EXPECT_EQ(diamonds, w.targets().size() + w.recording().moves.size())
      << "targets and their old places";
  EXPECT_EQ(stars, 3u);
  EXPECT_EQ(aircraft, 1u);
  EXPECT_GE(s.legend.entries.size(), 8u);
  EXPECT_FALSE(s.title.empty());
  EXPECT_TRUE(s.hud.show);
  EXPECT_EQ(s.view.xMinKm, f.battlefield.min.x());
  EXPECT_EQ(s.view.yMaxKm, f.battlefield.max.y());
}

TEST(MissionScene, ADestroyedUavIsMarkedWhereAndByWhich) {
  sim::Scenario sc = sim::loadScenario("scenarios/paper-fig4.json");
  sc.events.clear();
  sim::ThreatEvent pop;
  pop.kind = sim::ThreatEvent::Kind::AddRadar;
  pop.atTime = 2000.0;
  pop.radar.id = "AMBUSH";
  pop.radar.killRadius = 60.0;
  pop.radar.gain = sim::kDefaultRadarGainKm4;
  {
    sim::World probe(sc);
    while (probe.time() < 2000.0 - 1e-9) probe.step();
    pop.radar.position = probe.uav().position + planner::Vec2(10.0, 0.0);
  }
  sc.events = {pop};
  sim::World w(std::move(sc));
  w.run();
  ASSERT_EQ(w.outcome(), sim::Outcome::Destroyed);
  const render::Scene scene = missionScene(w, FigureOptions{});
  const planner::Vec2 at = w.recording().destroyed->position;
  const bool marked = std::any_of(scene.markers.begin(), scene.markers.end(), [&](const auto& m) {
    return m.shape == render::MarkerShape::X && m.positionKm == at;
  });
  EXPECT_TRUE(marked);
  const bool labelled = std::any_of(scene.labels.begin(), scene.labels.end(), [&](const auto& l) {
    return l.text == "destroyed by AMBUSH" && l.anchorKm == at;
  });
  EXPECT_TRUE(labelled);
  const auto& legend = scene.legend.entries;
  EXPECT_TRUE(std::any_of(legend.begin(), legend.end(),
                          [](const auto& e) { return e.label == "UAV destroyed"; }));
  // No other run's figure has it.
  const render::Scene paper =
      missionScene(testing::finishedWorld("scenarios/paper-fig4.json"), FigureOptions{});
  EXPECT_FALSE(std::any_of(paper.legend.entries.begin(), paper.legend.entries.end(),
                           [](const auto& e) { return e.label == "UAV destroyed"; }));
}

TEST(MissionScene, HiddenLayersAreLeftOut) {
  const sim::World w = testing::finishedWorld("scenarios/paper-fig4.json");
  FigureOptions o;
  o.hidden = parseLayers("voronoi,circles,legend");
  o.hud = false;
  const render::Scene s = missionScene(w, o);
  EXPECT_TRUE(s.circles.empty());
  EXPECT_EQ(countPolylines(s, pal::voronoiEdge, pal::voronoiEdgeWidthPx), 0u);
  EXPECT_TRUE(s.legend.entries.empty());
  EXPECT_FALSE(s.hud.show);
  EXPECT_THROW(parseLayers("voronoi,clouds"), std::invalid_argument);
}

render::Scene overlaysOnly() {
  render::Scene s;
  s.view = {0, 0, 1000, 1000};
  for (const char* label : {"Target", "Initial track", "Replanned track"})
    s.legend.entries.push_back({label, {}, {}, {}});
  s.hud.show = true;
  s.hud.rows = {{"time", "100 s"}, {"k", "0.50"}, {"target", "T1"}};
  return s;
}

render::Marker markerAt(double x, double y, render::MarkerShape shape) {
  render::Marker m;
  m.positionKm = {x, y};
  m.shape = shape;
  return m;
}

TEST(OverlayPlacement, UsualCornersWhenNothingIsInTheWay) {
  render::Scene s = overlaysOnly();
  placeOverlays(s, 1024, 1024);
  EXPECT_EQ(s.legend.position, render::LegendPosition::NorthEast);
  EXPECT_EQ(s.hud.corner, render::LegendPosition::NorthWest);
}

TEST(OverlayPlacement, NeitherBoxHidesATargetOrTheUav) {
  render::Scene s = overlaysOnly();
  s.markers.push_back(markerAt(960, 960, render::MarkerShape::Diamond));  // a target north-east
  s.markers.push_back(markerAt(40, 960, render::MarkerShape::Aircraft));  // the UAV north-west
  placeOverlays(s, 1024, 1024);
  EXPECT_NE(s.legend.position, render::LegendPosition::NorthEast);
  EXPECT_NE(s.legend.position, render::LegendPosition::NorthWest);
  EXPECT_NE(s.hud.corner, render::LegendPosition::NorthEast);
  EXPECT_NE(s.hud.corner, render::LegendPosition::NorthWest);
  EXPECT_NE(s.legend.position, s.hud.corner);
}

// The start is a square like a SAM site's but is no threat: a mission walled in at its start has
// nothing else to show, and the legend once hid it (a campaign's figure of a failure).
TEST(OverlayPlacement, TheLegendDoesNotHideTheStart) {
  render::Scene s = overlaysOnly();
  render::Marker start = markerAt(960, 960, render::MarkerShape::Square);
  start.fill = pal::startFill;
  s.markers.push_back(start);
  // Three SAM sites in each other corner: more clutter there than the start alone.
  for (const auto& [x, y] : {std::pair{40.0, 40.0}, {40.0, 960.0}, {960.0, 40.0}}) {
    for (int i = 0; i < 3; ++i) {
      render::Marker sam = markerAt(x + 10 * i, y, render::MarkerShape::Square);
      sam.fill = pal::samMarkerFill;
      s.markers.push_back(sam);
    }
  }
  placeOverlays(s, 1024, 1024);
  EXPECT_NE(s.legend.position, render::LegendPosition::NorthEast);
  EXPECT_NE(s.hud.corner, render::LegendPosition::NorthEast);
}

TEST(MissionScene, LegsFollowTheTargetsInOrder) {
  const sim::World w = testing::finishedWorld("scenarios/paper-fig4.json");
  const std::vector<Leg> legs = missionLegs(w);
  ASSERT_EQ(legs.size(), 3u);
  for (size_t i = 0; i < legs.size(); ++i) {
    EXPECT_EQ(legs[i].target, static_cast<int>(i));
    EXPECT_EQ(legs[i].replans.size(), 2u) << "initial plan and one replan after the move";
    EXPECT_TRUE(w.recording().replans[legs[i].replans[0]].initialOfLeg);
    EXPECT_DOUBLE_EQ(legs[i].endTime, w.targets()[i].hitTime);
    const render::Scene s = legScene(w, i, FigureOptions{});
    EXPECT_EQ(countPolylines(s, pal::initialTrack, pal::plannedWidthPx), 1u);
    EXPECT_EQ(countPolylines(s, pal::replannedTrack, pal::plannedWidthPx), 1u);
    EXPECT_FALSE(s.hud.show) << "a leg figure is a still";
  }
}

// Pixels along the flown replanned track are red; with the track layers hidden they are not.
TEST(MissionFigure, ReplannedTrackIsDrawnRedAlongItsPolyline) {
  const sim::World w = testing::finishedWorld("scenarios/k-change.json");
  FigureOptions o;
  o.hud = false;
  o.widthPx = o.heightPx = 512;
  o.hidden = {Layer::Legend};
  const render::Scene s = missionScene(w, o);
  const render::Image img = renderer().render(s);
  const render::PlotTransform t = renderer().layoutFor(s).transform;
  const int replanId = 1;
  ASSERT_FALSE(w.recording().replans.at(replanId).initialOfLeg);

  auto reddish = [&](const render::Image& im, const sim::Vec2& p) {
    const render::PixelPoint px = t.toPixel(p);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = static_cast<int>(px.x) + dx, y = static_cast<int>(px.y) + dy;
        if (x < 0 || y < 0 || x >= im.width || y >= im.height) continue;
        const uint8_t* c = &im.rgb[3 * (static_cast<size_t>(y) * im.width + x)];
        if (c[0] > 150 && c[1] < 90 && c[2] < 90) return true;
      }
    }
    return false;
  };
  size_t samples = 0, red = 0;
  for (const sim::TrackSample& ts : w.recording().track) {
    if (ts.planId != replanId || ts.time < 800 || w.targets()[0].hitTime - ts.time < 100) continue;
    if (ts.time - std::floor(ts.time / 200) * 200 > 1e-9) continue;  // every 200 s
    ++samples;
    red += reddish(img, ts.position) ? 1 : 0;
  }
  ASSERT_GE(samples, 10u);
  EXPECT_GE(red, samples * 9 / 10) << red << " of " << samples << " track points are red";

  o.hidden = {Layer::Legend, Layer::Flown, Layer::Planned};
  const render::Image bare = renderer().render(missionScene(w, o));
  size_t stillRed = 0;
  for (const sim::TrackSample& ts : w.recording().track)
    if (ts.planId == replanId && ts.time - std::floor(ts.time / 200) * 200 <= 1e-9)
      stillRed += reddish(bare, ts.position) ? 1 : 0;
  EXPECT_LE(stillRed, 1u) << "without the track layers the red is gone";
}

TEST(RunRenderer, FramesAllHaveTheRequestedSizeAndTwoRunsAreByteIdentical) {
  std::vector<std::filesystem::path> dirs = {freshDir("a"), freshDir("b")};
  for (const auto& dir : dirs) {
    RunRenderOptions ro;
    ro.width = 320;
    ro.height = 240;
    ro.frames = true;
    ro.frameEvery = 150;
    sim::World w(sim::loadScenario("scenarios/k-change.json"));
    RunRenderer r(dir.string(), ro, w.scenario().sim.timeLimit, w.scenario().sim.dt);
    r.afterStep(w);
    while (!w.done()) {
      w.step();
      r.afterStep(w);
    }
    const size_t frames = r.finish(w);
    EXPECT_EQ(frames, w.steps() / 150 + 1 + (w.steps() % 150 ? 1 : 0));
  }
  size_t checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dirs[0] / "frames")) {
    const render::Image img = render::readPng(entry.path().string());  // throws naming it
    EXPECT_EQ(img.width, 320);
    EXPECT_EQ(img.height, 240);
    EXPECT_EQ(fileBytes(entry.path()), fileBytes(dirs[1] / "frames" / entry.path().filename()))
        << entry.path().filename() << " differs between two runs";
    ++checked;
  }
  EXPECT_GT(checked, 5u);
  for (const char* still : {"figure.png", "leg-1.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dirs[0] / still)) << still;
    EXPECT_EQ(fileBytes(dirs[0] / still), fileBytes(dirs[1] / still)) << still;
  }
  for (const auto& dir : dirs) std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace uav::figure

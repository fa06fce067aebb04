// Golden images of mission figures: fixed scenarios at fixed times, 512x512, the scene without
// the HUD and with it as separate goldens (a font change must not mask a geometry change).
#include <gtest/gtest.h>

#include "figure/mission_scene.h"
#include "mission_fixture.h"
#include "render/figure_renderer.h"
#include "render/golden.h"

namespace uav::figure {
namespace {

render::FigureRenderer& renderer() {
  static render::FigureRenderer r(512, 512);
  return r;
}

FigureOptions at512(bool hud) {
  FigureOptions o;
  o.hud = hud;
  o.widthPx = o.heightPx = 512;
  return o;
}

FigureOptions noHud() {
  return at512(false);
}

TEST(GoldenFigure, PaperAfterTargetOneMovedWithoutHud) {
  const sim::World w = testing::worldAt("scenarios/paper-fig4.json", 6000);
  testing::expectMatchesGolden(renderer().render(missionScene(w, noHud())),
                               "figure/paper-t6000.png");
}

TEST(GoldenFigure, PaperAfterTargetOneMovedWithHud) {
  const sim::World w = testing::worldAt("scenarios/paper-fig4.json", 6000);
  testing::expectMatchesGolden(renderer().render(missionScene(w, at512(true))),
                               "figure/paper-t6000-hud.png");
}

TEST(GoldenFigure, PaperWholeMission) {
  const sim::World w = testing::finishedWorld("scenarios/paper-fig4.json");
  testing::expectMatchesGolden(renderer().render(missionScene(w, noHud())),
                               "figure/paper-mission.png");
}

TEST(GoldenFigure, PaperLegTwo) {
  const sim::World w = testing::finishedWorld("scenarios/paper-fig4.json");
  testing::expectMatchesGolden(renderer().render(legScene(w, 1, noHud())),
                               "figure/paper-leg-2.png");
}

TEST(GoldenFigure, PopUpThreatAfterTheReplan) {
  const sim::World w = testing::worldAt("scenarios/popup-threat.json", 2000);
  testing::expectMatchesGolden(renderer().render(missionScene(w, noHud())),
                               "figure/popup-t2000.png");
}

// The comparison must catch a missing Voronoi edge or a missing track, not only big changes.
// What the tolerance (0.1% bad pixels, RMS 1.0) can see: a thin line of about 60 px or more at
// 512x512. The longest edge is taken here; a very short edge (a few pixels) stays within it, as
// any anti-aliasing difference of that size must.
TEST(GoldenFigure, RemovingAnEdgeOrATrackFailsTheComparison) {
  const sim::World w = testing::worldAt("scenarios/paper-fig4.json", 6000);
  // Without the legend: an edge that runs under the legend box is hidden by it, whatever the
  // tolerance (the legend is placed where it hides least, which may be over the longest edge).
  FigureOptions options = noHud();
  options.hidden = {Layer::Legend};
  const render::Scene full = missionScene(w, options);
  const render::Image golden = renderer().render(full);

  size_t edge = SIZE_MAX, track = SIZE_MAX;
  double longest = 0.0;
  for (size_t i = 0; i < full.polylines.size(); ++i) {
    const render::Polyline& p = full.polylines[i];
    if (p.color == render::palette::voronoiEdge &&
        (p.pointsKm[1] - p.pointsKm[0]).norm() > longest) {
      longest = (p.pointsKm[1] - p.pointsKm[0]).norm();
      edge = i;
    }
    if (p.color == render::palette::replannedTrack && p.widthPx == render::palette::flownWidthPx)
      track = i;
  }
  ASSERT_NE(edge, SIZE_MAX);
  ASSERT_NE(track, SIZE_MAX);
  for (size_t drop : {edge, track}) {
    render::Scene cut = full;
    cut.polylines.erase(cut.polylines.begin() + static_cast<long>(drop));
    const render::ImageComparison c = render::compareImages(renderer().render(cut), golden, 3);
    EXPECT_FALSE(
        c.within(testing::GoldenTolerance{}.maxBadFraction, testing::GoldenTolerance{}.maxRms))
        << "dropping polyline " << drop << " passes: " << c.summary();
  }
}

}  // namespace
}  // namespace uav::figure

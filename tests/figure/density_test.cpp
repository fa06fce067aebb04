// Figures at any density, as behaviour: the paper's figures keep the paper style; dense fields
// shrink, thin and drop what would crowd the plot; the heat layer is the planner's threat sums;
// the legend never hides the target however many threats there are.
#include <gtest/gtest.h>

#include <cmath>

#include "figure/density_style.h"
#include "figure/heat_layer.h"
#include "figure/layers.h"
#include "figure/mission_scene.h"
#include "figure/overlay_placement.h"
#include "mission_fixture.h"
#include "planner/field_generators.h"
#include "scale_fixture.h"

namespace uav::figure {
namespace {

namespace pal = render::palette;

planner::Planner plannerOf(int radars, uint64_t seed) {
  planner::PlannerParams params;
  params.k = 0.5;
  return planner::Planner(planner::scaleField(seed, radars), params);
}

TEST(DensityStyle, ThePaperScenariosKeepThePaperStyleAtEveryFigureSize) {
  for (const char* path : {"scenarios/paper-fig4.json", "scenarios/popup-threat.json",
                           "scenarios/k-change.json", "scenarios/target-moves-twice.json"}) {
    const sim::World w = testing::worldAt(path, 0);
    const planner::Rect& b = w.threats().battlefield;
    const render::ViewRect view{b.min.x(), b.min.y(), b.max.x(), b.max.y()};
    for (int size : {256, 512, 1024, 2048})
      EXPECT_EQ(densityStyle(screenDensity(w.planner(), view, size, size)), DensityStyle{})
          << path << " at " << size;
  }
}

TEST(DensityStyle, TheIdentityBelowTheThresholdsAndSmallerFewerThingsAbove) {
  ScreenDensity d;
  d.plotAreaPx2 = 400.0 * 400.0;
  d.threatsInView = 100;  // 40 px apart: the paper's
  d.edgeLengthPx = kPaperEdgeInk * d.plotAreaPx2 / pal::voronoiEdgeWidthPx;
  EXPECT_EQ(densityStyle(d), DensityStyle{});

  d.threatsInView = 400;  // 20 px apart
  const DensityStyle mid = densityStyle(d);
  EXPECT_TRUE(mid.unionFills);
  EXPECT_LT(mid.radarMarkerPx, pal::radarMarkerSizePx);
  EXPECT_GE(mid.radarMarkerPx, 0.45f * pal::radarMarkerSizePx);
  EXPECT_LT(mid.outlineWidthPx, pal::killZoneStrokeWidthPx);
  EXPECT_TRUE(mid.labels);
  EXPECT_EQ(mid.labelFit, render::LabelFit::IfRoom);

  d.threatsInView = 4000;  // about 6 px apart: the kill zones alone
  const DensityStyle crowded = densityStyle(d);
  EXPECT_TRUE(crowded.unionFills);
  EXPECT_EQ(crowded.radarMarkerPx, 0.0f);
  EXPECT_EQ(crowded.samMarkerPx, 0.0f);
  EXPECT_EQ(crowded.outlineWidthPx, 0.0f);
  EXPECT_FALSE(crowded.labels);
  EXPECT_FALSE(crowded.samRanges);
  EXPECT_FALSE(crowded.lethalEdges);
}

TEST(DensityStyle, EdgesInkAtMostTheirShareOfThePlotHoweverManyTheyAre) {
  ScreenDensity d;
  d.plotAreaPx2 = 870.0 * 870.0;
  d.threatsInView = 1;
  for (double perPx2 : {0.01, 0.1, 1.0, 5.0}) {
    d.edgeLengthPx = perPx2 * d.plotAreaPx2;
    const DensityStyle s = densityStyle(d);
    const double ink = d.edgeLengthPx * s.edgeWidthPx / d.plotAreaPx2;
    // At most the share, unless the edges are as faint as they get.
    if (s.edgeWidthPx > kFaintestEdgePx) {
      EXPECT_LE(ink, kPaperEdgeInk + 1e-6) << perPx2;
    }
    EXPECT_GE(s.edgeWidthPx, kFaintestEdgePx);
    EXPECT_LE(s.edgeWidthPx, pal::voronoiEdgeWidthPx);
  }
}

TEST(DensityStyle, ZoomingInOnADenseFieldBringsThePaperStyleBack) {
  const planner::Planner p = plannerOf(1000, 11);
  const DensityStyle whole = densityStyle(screenDensity(p, {0, 0, 4000, 4000}, 512, 512));
  EXPECT_TRUE(whole.unionFills);
  const DensityStyle zoomed = densityStyle(screenDensity(p, {1800, 1800, 2200, 2200}, 512, 512));
  EXPECT_EQ(zoomed, DensityStyle{}) << "10 of 1,000 threats in a tenth of the field";
}

TEST(MissionScene, ThePaperFigureIsDrawnThePaperWay) {
  const sim::World w = testing::finishedWorld("scenarios/paper-fig4.json");
  const render::Scene s = missionScene(w, FigureOptions{});
  EXPECT_TRUE(s.discUnions.empty());
  EXPECT_FALSE(s.heat.has_value());
  for (const render::Label& l : s.labels) EXPECT_EQ(l.fit, render::LabelFit::Always) << l.text;
  for (const render::Marker& m : s.markers) {
    if (m.shape == render::MarkerShape::Triangle) {
      EXPECT_EQ(m.sizePx, pal::radarMarkerSizePx);
    }
  }
}

TEST(MissionScene, ADenseFieldIsOneLayerOfKillZonesWithFittedLabels) {
  const sim::World w = testing::finishedScaleWorld(1000, 7);
  FigureOptions o;
  o.widthPx = o.heightPx = 512;
  const render::Scene s = missionScene(w, o);
  ASSERT_FALSE(s.discUnions.empty());
  EXPECT_EQ(s.discUnions.front().discs.size(), w.threats().radars.size());
  size_t threatLabels = 0;
  for (const render::Label& l : s.labels) threatLabels += l.fit == render::LabelFit::IfRoom;
  EXPECT_GT(threatLabels, s.maxFittedLabels) << "candidates; the renderer keeps those that fit";
  // The target's label is always drawn.
  for (const render::Label& l : s.labels) {
    if (l.text == "T1") {
      EXPECT_EQ(l.fit, render::LabelFit::Always);
    }
  }
}

TEST(OverlayPlacement, ThousandsOfThreatsNeverPushTheLegendOverTheTarget) {
  render::Scene s;
  s.view = {0, 0, 4000, 4000};
  // Threats everywhere but fewest in the north-east, where the target is.
  render::DiscUnion zones;
  for (int i = 0; i < 200; ++i)
    for (int j = 0; j < 200; ++j)
      if (i < 150 || j < 150 || (i + j) % 3 == 0)
        zones.discs.push_back({{20.0 * i + 10, 20.0 * j + 10}, 4.0});
  s.discUnions.push_back(zones);
  render::Marker target;
  target.positionKm = {3800, 3800};
  target.shape = render::MarkerShape::Diamond;
  s.markers.push_back(target);
  s.legend.entries.push_back({"Kill zone", render::LegendPatch{}, std::nullopt, std::nullopt});
  s.legend.entries.push_back({"Target", std::nullopt, std::nullopt, render::LegendMarker{}});
  placeOverlays(s, 512, 512);
  EXPECT_NE(s.legend.position, render::LegendPosition::NorthEast);
}

TEST(HeatLayer, TheGridIsThePlannersThreatSumsAtTheCellCentres) {
  for (int radars : {20, 2000}) {  // the exact loops, and the split sums above 1,000 threats
    const planner::Planner p = plannerOf(radars, 5);
    const DensityGrid g = radarDensityGrid(p, {0, 0, 4000, 4000}, 37, 23);
    ASSERT_EQ(g.density.size(), 37u * 23u);
    for (int j = 0; j < g.rows; j += 5) {
      for (int i = 0; i < g.columns; i += 4) {
        const planner::Vec2 c = g.cellCentre(i, j);
        EXPECT_EQ(g.density[j * g.columns + i], p.threatSums().radar(c)) << radars;
        double exact = 0.0;
        for (const planner::Radar& r : p.field().radars) {
          const double d2 = (c - r.position).squaredNorm();
          exact += r.gain / (d2 * d2);
        }
        EXPECT_NEAR(g.density[j * g.columns + i], exact, 1e-6 * exact) << radars;
        EXPECT_EQ(g.inKillZone[j * g.columns + i], p.field().inKillZone(c));
      }
    }
    EXPECT_NEAR(g.cellCentre(0, 0).x(), 4000.0 / 37 / 2, 1e-9);
  }
}

TEST(HeatLayer, TheRangeSpansOneToFiveDecadesOfTheFlyableCells) {
  const planner::Planner p = plannerOf(1000, 5);
  const DensityGrid g = radarDensityGrid(p, {0, 0, 4000, 4000}, 100, 100);
  const std::optional<HeatRange> r = heatRange(g);
  ASSERT_TRUE(r.has_value());
  EXPECT_GE(r->highLog10 - r->lowLog10, 1.0 - 1e-12);
  EXPECT_LE(r->highLog10 - r->lowLog10, kHeatMaxDecades + 1e-12);
  size_t above = 0, flyable = 0, killAbove = 0, kill = 0;
  for (size_t k = 0; k < g.density.size(); ++k) {
    const bool over = std::log10(g.density[k]) > r->highLog10;
    (g.inKillZone[k] ? killAbove : above) += over;
    (g.inKillZone[k] ? kill : flyable) += 1;
  }
  EXPECT_LE(above, flyable / 100 + 1) << "the top is the flyable cells' 99th percentile";
  EXPECT_GT(killAbove, kill / 2) << "inside kill zones the density is above the scale";
}

TEST(HeatLayer, LogTicksAreDecadesLabelledForReading) {
  std::vector<render::ColorBarTick> t = logTicks({-6.2, -1.5});
  ASSERT_EQ(t.size(), 5u);
  EXPECT_EQ(t[0].label, "1e-6");
  EXPECT_EQ(t[3].label, "0.001");
  EXPECT_EQ(t[4].label, "0.01");
  EXPECT_FLOAT_EQ(t[4].value, -2.0f);
  t = logTicks({0.2, 1.6});  // one power of ten inside: 2 and 5 times them too
  std::vector<std::string> labels;
  for (const auto& tick : t) labels.push_back(tick.label);
  EXPECT_EQ(labels, (std::vector<std::string>{"2", "5", "10", "20"}));
  t = logTicks({-4.0, 5.0});  // ten decades: every second one
  EXPECT_EQ(t.size(), 5u);
  EXPECT_EQ(t.back().label, "1e4");
}

TEST(HeatLayer, DrawnOnlyWhenShownAndSizedToTheFigure) {
  const sim::World w = testing::worldAt("scenarios/paper-fig4.json", 0);
  FigureOptions o;
  o.widthPx = o.heightPx = 512;
  EXPECT_FALSE(missionScene(w, o).heat.has_value());
  o.shown = {Layer::Heat};
  const render::Scene s = missionScene(w, o);
  ASSERT_TRUE(s.heat.has_value());
  const double cellPx =
      estimatedPxPerKm(s.view, 512, 512) * (s.view.xMaxKm - s.view.xMinKm) / s.heat->columns;
  EXPECT_LE(cellPx, kHeatCellPx);
  EXPECT_EQ(s.heat->values.size(), static_cast<size_t>(s.heat->columns * s.heat->rows));
  EXPECT_LT(s.heat->low, s.heat->high);
  EXPECT_FALSE(s.heat->ticks.empty());
}

TEST(Layers, HeatIsShownOnRequestAndNotAmongTheLayersToHide) {
  EXPECT_EQ(parseOptionalLayers("heat"), std::set<Layer>{Layer::Heat});
  EXPECT_THROW(parseOptionalLayers("voronoi"), std::invalid_argument);
  EXPECT_THROW(parseLayers("heat"), std::invalid_argument);
  for (const auto& [layer, name] : layerNames()) EXPECT_NE(layer, Layer::Heat) << name;
}

}  // namespace
}  // namespace uav::figure

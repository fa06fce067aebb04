// The pieces the exports are made of: geodesic thinning, circles, mapped lines, threat
// lifetimes, KML times and the JSON text of printed degrees.
#include <gtest/gtest.h>

#include "geo/export.h"
#include "geo/geodesic.h"
#include "geo/ground_measures.h"
#include "geo/json_text.h"
#include "geo/kml_time.h"
#include "geo/run_features.h"
#include "geo/threat_lifetimes.h"

namespace uav::geo {
namespace {

using planner::Vec2;
using test::Place;

Place placeOf(const LatLon& p) {
  return {p.latDeg, p.lonDeg};
}

TEST(ThinGeodesic, EveryPointStaysWithinTheToleranceOfTheGeodesicLegs) {
  // A wavy line 2,000 km long at 60 N, a point every 2 km.
  std::vector<LatLon> line;
  for (int i = 0; i <= 1000; ++i) {
    const double t = i / 1000.0;
    line.push_back({60.0 + 0.5 * std::sin(9.0 * t) + 0.05 * std::sin(50.0 * t), -10.0 + 36.0 * t});
  }
  for (double tol : {10.0, 100.0, 5000.0}) {
    const std::vector<size_t> kept = thinGeodesic(line, tol);
    ASSERT_GE(kept.size(), 2u);
    EXPECT_EQ(kept.front(), 0u);
    EXPECT_EQ(kept.back(), line.size() - 1);
    EXPECT_LT(kept.size(), line.size());
    for (size_t k = 1; k < kept.size(); ++k)
      for (size_t i = kept[k - 1] + 1; i < kept[k]; ++i)
        ASSERT_LE(
            test::footOnLeg(placeOf(line[i]), placeOf(line[kept[k - 1]]), placeOf(line[kept[k]]))
                .distanceM,
            tol + 1e-4)
            << "tolerance " << tol << ", point " << i;
  }
  EXPECT_LT(thinGeodesic(line, 5000.0).size(), thinGeodesic(line, 10.0).size());
}

TEST(DistanceToGeodesicSegment, AgreesWithASearchAlongTheLegNearFarAndPastTheEnds) {
  const LatLon a{-30.0, 10.0}, b{-25.0, 40.0};
  for (const LatLon p : {LatLon{-27.0, 25.0}, LatLon{-10.0, 20.0}, LatLon{-40.0, 5.0},
                         LatLon{-20.0, 45.0}, LatLon{-30.0, 10.0}, LatLon{10.0, 30.0}}) {
    const double expected = test::footOnLeg(placeOf(p), placeOf(a), placeOf(b)).distanceM;
    EXPECT_NEAR(distanceToGeodesicSegmentM(p, a, b), expected, 1e-3)
        << p.latDeg << ", " << p.lonDeg;
  }
  EXPECT_NEAR(distanceToGeodesicSegmentM({1, 1}, {0, 0}, {0, 0}), geodesicDistanceM({1, 1}, {0, 0}),
              1e-9);
}

TEST(GeodesicCircle, IsClosedCounterclockwiseAndItsVerticesAreBounded) {
  EXPECT_EQ(circleVertexCount(0.0), kCircleMinVertices);
  EXPECT_EQ(circleVertexCount(0.5), kCircleMinVertices);
  EXPECT_EQ(circleVertexCount(1e12), kCircleMaxVertices) << "a radius past the Earth: no blow-up";
  EXPECT_GT(circleVertexCount(140e3), 800);
  const std::vector<LatLon> ring = geodesicCircle({70.0, 100.0}, 50e3);
  ASSERT_EQ(ring.size(), size_t(circleVertexCount(50e3)) + 1);
  EXPECT_EQ(ring.front().latDeg, ring.back().latDeg);
  EXPECT_EQ(ring.front().lonDeg, ring.back().lonDeg);
  double area = 0;  // in longitude and latitude: positive counterclockwise
  for (size_t i = 1; i < ring.size(); ++i)
    area += ring[i - 1].lonDeg * ring[i].latDeg - ring[i].lonDeg * ring[i - 1].latDeg;
  EXPECT_GT(area, 0.0);
  for (const LatLon& p : ring) EXPECT_NEAR(geodesicDistanceM({70.0, 100.0}, p), 50e3, 1e-6);
}

TEST(MapLine, ChordsStayWithinAMetreOfTheMappedSegmentAndKeepEveryPoint) {
  const GeoReference g(sim::GeoSpec{-18.0, 20.0});
  const std::vector<Vec2> km{{0, 3500}, {2500, 2600}, {3600, 200}};
  const std::vector<LatLon> line = mapLine(km, g);
  ASSERT_GT(line.size(), 100u) << "densified";
  std::vector<Place> places;
  for (const LatLon& p : line) places.push_back(placeOf(p));
  for (const Vec2& k : km) {
    const LatLon p = g.toLatLon(k);
    bool kept = false;
    for (const LatLon& q : line) kept |= geodesicDistanceM(p, q) < 0.001;
    EXPECT_TRUE(kept) << "the given points are vertices";
  }
  double worst = 0;
  for (size_t s = 0; s + 1 < km.size(); ++s)
    for (int i = 0; i <= 1000; ++i) {
      const Place q = placeOf(g.toLatLon(km[s] + (km[s + 1] - km[s]) * (i / 1000.0)));
      double d = INFINITY;
      for (size_t j = 1; j < places.size(); ++j)
        if (test::groundDistanceM(q, places[j]) < 30e3)
          d = std::min(d, test::distanceToShortSegmentM(q, places[j - 1], places[j]));
      worst = std::max(worst, d);
    }
  EXPECT_LE(worst, kMappedChordToleranceM + 0.001) << "0.8 mm of printing on top";
  // The flown track's steps (1 km) need no points between.
  const std::vector<Vec2> steps{{0, 3500}, {1, 3500}, {2, 3500.5}};
  EXPECT_EQ(mapLine(steps, g).size(), 3u);
}

TEST(ThreatLifetimes, FeatureIdsStayUniqueWhenAThreatIsNamedLikeASecondLifetime) {
  sim::Scenario sc;
  sc.threats.radars.push_back({"R7", {0, 0}, 10, 1});
  sim::ThreatEvent remove;
  remove.kind = sim::ThreatEvent::Kind::Remove;
  remove.atTime = 10;
  remove.threatId = "R7";
  sim::ThreatEvent again;
  again.kind = sim::ThreatEvent::Kind::AddRadar;
  again.atTime = 20;
  again.radar = {"R7", {5, 5}, 10, 1};
  sim::ThreatEvent named = again;
  named.atTime = 30;
  named.radar.id = "R7#2";
  sc.events = {remove, again, named};
  const std::vector<ThreatLifetime> t = threatLifetimes(sc);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].featureId, "R7");
  EXPECT_EQ(t[0].removedS, std::optional<double>(10.0));
  EXPECT_EQ(t[1].featureId, "R7#2");
  EXPECT_EQ(t[1].lifetime, 2);
  EXPECT_EQ(t[1].appearsS, 20.0);
  EXPECT_EQ(t[2].id, "R7#2");
  EXPECT_EQ(t[2].featureId, "R7#2#2");
}

TEST(KmlTime, CountsFromTheEpochWithMillisecondsAndStopsAtTheYear9999) {
  EXPECT_EQ(kmlTime(0), "1970-01-01T00:00:00Z");
  EXPECT_EQ(kmlTime(3000), "1970-01-01T00:50:00Z");
  EXPECT_EQ(kmlTime(1.5), "1970-01-01T00:00:01.5Z");
  EXPECT_EQ(kmlTime(0.0004), "1970-01-01T00:00:00Z");
  EXPECT_EQ(kmlTime(86400.0 * 366 + 3661.25), "1971-01-02T01:01:01.25Z");
  EXPECT_EQ(kmlTime(951782400), "2000-02-29T00:00:00Z");
  EXPECT_EQ(kmlTime(1e300), "9999-12-31T23:59:59Z");
  EXPECT_EQ(kmlTime(253402300799.9999), "9999-12-31T23:59:59Z");
  EXPECT_EQ(kmlTime(-5), "1970-01-01T00:00:00Z");
  EXPECT_EQ(kmlTime(std::nan("")), "1970-01-01T00:00:00Z");
}

TEST(JsonText, LaysOutLikeDumpWithFloatsInTheirShortestForm) {
  const nlohmann::ordered_json j{{"a", {1, 2, nullptr, true, "x\"y"}},
                                 {"b", nlohmann::ordered_json::object()},
                                 {"c", nlohmann::ordered_json::array()}};
  EXPECT_EQ(jsonText(j), j.dump());
  EXPECT_EQ(jsonText(j, 4), j.dump(4));
  EXPECT_EQ(jsonText(nlohmann::ordered_json::array({20.12864787, 100.0, -0.5, 1e-9, INFINITY})),
            "[20.12864787,100.0,-0.5,1e-09,null]");
  const double x = 20.12864787;
  EXPECT_EQ(nlohmann::json::parse(jsonText(nlohmann::ordered_json(x))).get<double>(), x);
}

}  // namespace
}  // namespace uav::geo

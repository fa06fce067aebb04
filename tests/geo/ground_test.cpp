// The paper mission's exports measured on the ground, with GeographicLib: kill zones and SAM
// ranges are circles of their radius about each threat's place on the ellipsoid, and the
// geodesic legs between the QGroundControl waypoints keep within the tolerance of the mapped
// track, both ways.
#include <gtest/gtest.h>

#include <map>

#include "geo/export.h"
#include "geo/ground_measures.h"
#include "geo/recorded_run.h"

namespace uav::geo {
namespace {

using nlohmann::json;
using test::groundDistanceM;
using test::Place;
using test::placeOf;

class PaperOnTheGround : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    run_ = new RunRecord(test::paperRun());
    geo_ = new GeoReference(*run_->scenario.geo);
    geojson_ = new json(json::parse(exportGeoJson(*run_, *geo_)));
  }
  static void TearDownTestSuite() {
    delete geojson_;
    delete geo_;
    delete run_;
  }
  static Place exactPlace(const planner::Vec2& km) {
    const LatLon p = geo_->toLatLon(km);
    return {p.latDeg, p.lonDeg};
  }
  static RunRecord* run_;
  static GeoReference* geo_;
  static json* geojson_;
};
RunRecord* PaperOnTheGround::run_ = nullptr;
GeoReference* PaperOnTheGround::geo_ = nullptr;
json* PaperOnTheGround::geojson_ = nullptr;

// R4 of the paper, 4,200 km from the origin, drawn as the plane's circle mapped point by point
// was 130 to 140 km across on the ground instead of 140.
TEST_F(PaperOnTheGround, KillZonesAndSamRangesAreGeodesicCirclesOfTheirRadiusWithinAMetre) {
  std::map<std::string, std::pair<Place, double>> circles;  // "kill_zone R4" -> centre, radius m
  for (const planner::Radar& r : run_->scenario.threats.radars)
    circles["kill_zone " + r.id] = {exactPlace(r.position), r.killRadius * 1000.0};
  for (const planner::SamSite& s : run_->scenario.threats.sams)
    circles["sam_range " + s.id] = {exactPlace(s.position), s.range * 1000.0};
  size_t seen = 0;
  double worstVertex = 0, worstSag = 0;
  for (const json& f : (*geojson_)["features"]) {
    const std::string kind = f["properties"]["kind"];
    if (kind != "kill_zone" && kind != "sam_range") continue;
    const std::string key = kind + " " + f["properties"]["id"].get<std::string>();
    ASSERT_TRUE(circles.count(key)) << key;
    ++seen;
    const auto [centre, radius] = circles[key];
    const json& ring = f["geometry"]["coordinates"][0];
    ASSERT_GE(ring.size(), 73u) << key;
    EXPECT_EQ(ring.front(), ring.back()) << key;
    for (size_t i = 0; i < ring.size(); ++i) {
      const double d = groundDistanceM(centre, placeOf(ring[i]));
      worstVertex = std::max(worstVertex, std::abs(d - radius));
      ASSERT_NEAR(d, radius, 1.0) << key << " vertex " << i;
      if (i == 0) continue;
      // An edge, drawn straight in longitude and latitude, stays within a metre inside.
      const Place a = placeOf(ring[i - 1]), b = placeOf(ring[i]);
      const double mid = groundDistanceM(centre, {0.5 * (a.lat + b.lat), 0.5 * (a.lon + b.lon)});
      worstSag = std::max(worstSag, radius - mid);
      ASSERT_NEAR(mid, radius, 1.0) << key << " edge " << i;
    }
  }
  EXPECT_EQ(seen, circles.size()) << "every radar's kill zone and every SAM site's range";
  std::printf("kill zones and SAM ranges: vertices within %.2g m of the radius, edges sag %.2g m\n",
              worstVertex, worstSag);
}

// The waypoints were thinned in the plane: the geodesic legs between them strayed 6.6 km
// from the mapped track (leg 63) where 50 m was asked.
TEST_F(PaperOnTheGround, GeodesicLegsBetweenTheWaypointsKeepWithinTheToleranceOfTheMappedTrack) {
  std::vector<Place> track;  // the mapped track, as the GeoJSON export draws it
  for (const json& f : (*geojson_)["features"])
    if (f["properties"]["kind"] == "flown_track")
      for (const json& p : f["geometry"]["coordinates"]) track.push_back(placeOf(p));
  ASSERT_GT(track.size(), 9000u);
  for (double toleranceM : {50.0, 1000.0}) {
    QgcOptions o;
    o.toleranceM = toleranceM;
    size_t n = 0;
    const json plan = json::parse(exportQgcPlan(*run_, *geo_, o, n));
    std::vector<size_t> at;  // each waypoint's index in the track
    for (const json& item : plan["mission"]["items"]) {
      const Place w{item["params"][4].get<double>(), item["params"][5].get<double>()};
      size_t j = at.empty() ? 0 : at.back();
      while (j < track.size() && groundDistanceM(w, track[j]) > 0.05) ++j;
      ASSERT_LT(j, track.size()) << "a waypoint on the track";
      at.push_back(j);
    }
    ASSERT_EQ(at.front(), 0u);
    ASSERT_EQ(at.back(), track.size() - 1);
    double worstPoint = 0, worstLeg = 0;
    size_t worstLegAt = 0;
    for (size_t k = 1; k < at.size(); ++k) {
      const Place a = track[at[k - 1]], b = track[at[k]];
      // Every mapped point the leg skips lies within the tolerance of the leg...
      std::vector<double> along(at[k] - at[k - 1] + 1, 0.0);  // each track point's foot on the leg
      for (size_t i = at[k - 1]; i <= at[k]; ++i) {
        const test::LegFoot foot = test::footOnLeg(track[i], a, b);
        along[i - at[k - 1]] = foot.alongM;
        if (i > at[k - 1] && i < at[k]) worstPoint = std::max(worstPoint, foot.distanceM);
      }
      // ...and every point of the leg (sampled each km) within the tolerance of the track: of
      // the track's segments, those whose feet lie near the sample's place along the leg.
      const auto line = GeographicLib::Geodesic::WGS84().InverseLine(a.lat, a.lon, b.lat, b.lon);
      const int samples = std::max(1, int(std::ceil(line.Distance() / 1000.0)));
      for (int s = 0; s <= samples; ++s) {
        const double sAlong = line.Distance() * s / samples;
        Place q;
        line.Position(sAlong, q.lat, q.lon);
        double d = INFINITY;
        for (size_t i = at[k - 1]; i < at[k]; ++i) {
          const double lo = std::min(along[i - at[k - 1]], along[i + 1 - at[k - 1]]);
          const double hi = std::max(along[i - at[k - 1]], along[i + 1 - at[k - 1]]);
          if (sAlong < lo - 2.0 * toleranceM - 10.0 || sAlong > hi + 2.0 * toleranceM + 10.0)
            continue;
          d = std::min(d, test::distanceToShortSegmentM(q, track[i], track[i + 1]));
        }
        if (d > worstLeg) worstLeg = d, worstLegAt = k;
      }
    }
    std::printf(
        "%zu waypoints at %g m: skipped points within %.4g m of the legs, legs within "
        "%.4g m of the track (leg %zu)\n",
        n, toleranceM, worstPoint, worstLeg, worstLegAt);
    // 0.1 mm: how closely the golden-section search and the sampling meet the exact measure.
    EXPECT_LE(worstPoint, toleranceM + 1e-4) << toleranceM << " m";
    EXPECT_LE(worstLeg, toleranceM + 1e-4) << toleranceM << " m, leg " << worstLegAt;
  }
}

// docs/export.md, "The map": the numbers it gives.
TEST_F(PaperOnTheGround, TheFieldIsStretchedAcrossTheDirectionFromTheOriginAsDocumented) {
  EXPECT_NEAR(geo_->acrossScale({-300, 0}), 0.9996, 5e-5);
  EXPECT_NEAR(geo_->acrossScale({3700, 0}), 0.9445, 5e-5);
  EXPECT_NEAR(geo_->acrossScale({-300, 4000}), 0.9350, 5e-5);
  EXPECT_NEAR(geo_->acrossScale({3700, 4000}), 0.8820, 5e-5);
  EXPECT_NEAR(geo_->acrossScale({3100, 2850}), 0.9285, 5e-5) << "R4";
  EXPECT_NEAR(geo_->acrossScale({0, 0}), 1.0, 1e-12);
  // The flown track: 9,493 km in the plane, 1.8 % less on the ground.
  const json* track = nullptr;
  for (const json& f : (*geojson_)["features"])
    if (f["properties"]["kind"] == "flown_track") track = &f;
  ASSERT_NE(track, nullptr);
  double metres = 0;
  const json& c = (*track)["geometry"]["coordinates"];
  for (size_t i = 1; i < c.size(); ++i) metres += groundDistanceM(placeOf(c[i - 1]), placeOf(c[i]));
  EXPECT_NEAR((*track)["properties"]["geodesic_length_km"].get<double>(), metres / 1000.0, 1e-6);
  EXPECT_NEAR(metres / 1000.0, 9322.9, 0.05);
  EXPECT_NEAR((*track)["properties"]["length_km"].get<double>(), 9493.0, 0.05);
}

// What the planner keeps out of in the plane it keeps out of on the ground too, with less to
// spare (R4: 333 km in the plane, 309 km on the ground).
TEST_F(PaperOnTheGround, TheFlownTrackKeepsOutOfEveryKillZoneAndSamRangeOnTheGround) {
  std::vector<Place> track;
  for (const json& f : (*geojson_)["features"])
    if (f["properties"]["kind"] == "flown_track")
      for (const json& p : f["geometry"]["coordinates"]) track.push_back(placeOf(p));
  auto closest = [&](const Place& c) {
    double best = INFINITY;
    for (const Place& p : track) best = std::min(best, groundDistanceM(c, p));
    return best;
  };
  double radarSpare = INFINITY, samSpare = INFINITY;  // m
  for (const planner::Radar& r : run_->scenario.threats.radars)
    radarSpare = std::min(radarSpare, closest(exactPlace(r.position)) - r.killRadius * 1000.0);
  for (const planner::SamSite& s : run_->scenario.threats.sams)
    samSpare = std::min(samSpare, closest(exactPlace(s.position)) - s.range * 1000.0);
  std::printf("out of every kill zone by %.1f km, every SAM range by %.1f km\n", radarSpare / 1000,
              samSpare / 1000);
  EXPECT_GT(radarSpare, 150e3);
  EXPECT_GT(samSpare, 70e3);
  const planner::Radar& r4 = run_->scenario.threats.radars[3];
  EXPECT_NEAR(closest(exactPlace(r4.position)) / 1000.0, 309.1, 0.05);
}

}  // namespace
}  // namespace uav::geo

// How many digits the exports print, and what comes back: km -> printed degrees -> km, and a
// scenario's threats exported and imported again (docs/export.md, "Coordinates").
#include <gtest/gtest.h>

#include <cctype>

#include "geo/export.h"
#include "geo/recorded_run.h"
#include "geo/threat_import.h"

namespace uav::geo {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using planner::Vec2;

/// The round trips docs/export.md states, as measured on the paper's export, mm.
constexpr double kTrackRoundTripMm = 0.844;
constexpr double kThreatRoundTripMm = 0.640;

/// The most digits after a decimal point in the geometries of a GeoJSON export (each feature
/// on a line of its own, its geometry last).
int mostDecimalsInGeometries(const std::string& text) {
  int most = 0;
  for (size_t line = 0; line < text.size();) {
    const size_t end = std::min(text.find('\n', line), text.size());
    const size_t geometry = text.find("\"geometry\"", line);
    for (size_t i = geometry; geometry < end && i < end; ++i) {
      if (text[i] != '.') continue;
      int digits = 0;
      while (i + 1 < end && std::isdigit(static_cast<unsigned char>(text[i + 1]))) ++digits, ++i;
      most = std::max(most, digits);
    }
    line = end + 1;
  }
  return most;
}

class PaperCoordinates : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    run_ = new RunRecord(test::paperRun());
    geo_ = new GeoReference(*run_->scenario.geo);
    text_ = new std::string(exportGeoJson(*run_, *geo_));
  }
  static void TearDownTestSuite() {
    delete text_;
    delete geo_;
    delete run_;
  }
  static RunRecord* run_;
  static GeoReference* geo_;
  static std::string* text_;
};
RunRecord* PaperCoordinates::run_ = nullptr;
GeoReference* PaperCoordinates::geo_ = nullptr;
std::string* PaperCoordinates::text_ = nullptr;

// docs/export.md said a millimetre; the exports printed 7 decimals, 7.9 mm at worst.
TEST_F(PaperCoordinates, TheTracksPrintedDegreesComeBackWithinAMillimetre) {
  const json doc = json::parse(*text_);
  const json* track = nullptr;
  for (const json& f : doc["features"])
    if (f["properties"]["kind"] == "flown_track") track = &f["geometry"]["coordinates"];
  ASSERT_NE(track, nullptr);
  ASSERT_EQ(track->size(), run_->track.size() + 1) << "the start, then every step";
  double worst = 0;
  for (size_t i = 0; i < track->size(); ++i) {
    const Vec2 km = i == 0 ? run_->scenario.uav.start : run_->track[i - 1].km;
    const Vec2 back = geo_->toKm({(*track)[i][1].get<double>(), (*track)[i][0].get<double>()});
    worst = std::max(worst, (back - km).norm() * 1e6);
  }
  std::printf("the track's %zu points come back within %.3f mm\n", track->size(), worst);
  EXPECT_LT(worst, 1.0);
  // What docs/export.md says it measured.
  EXPECT_NEAR(worst, kTrackRoundTripMm, 0.0005);
  // No more digits than that: 8 decimals at most in every geometry (the last member of each
  // feature's line), and 8 where they are needed.
  EXPECT_EQ(mostDecimalsInGeometries(*text_), 8);
}

TEST_F(PaperCoordinates, ThreatsExportedAndImportedComeBackWithinAMillimetre) {
  const fs::path dir =
      fs::temp_directory_path() / ("uavsim-roundtrip-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // Only the threat points of the export, the layer a GIS user would make of it.
  const json doc = json::parse(*text_);
  json layer{{"type", "FeatureCollection"}, {"features", json::array()}};
  for (const json& f : doc["features"]) {
    const std::string kind = f["properties"]["kind"];
    if (kind == "radar" || kind == "sam") layer["features"].push_back(f);
  }
  std::ofstream(dir / "threats.geojson") << layer.dump();
  const auto threats = importThreats((dir / "threats.geojson").string(), *run_->scenario.geo);
  fs::remove_all(dir);
  ASSERT_EQ(threats["radars"].size(), run_->scenario.threats.radars.size());
  ASSERT_EQ(threats["sams"].size(), run_->scenario.threats.sams.size());
  double worst = 0;
  auto compare = [&](const json& t, const std::string& id, const Vec2& km) {
    EXPECT_EQ(t["id"], id);
    const Vec2 p(t["position_km"][0].get<double>(), t["position_km"][1].get<double>());
    worst = std::max(worst, (p - km).norm() * 1e6);
  };
  for (size_t i = 0; i < threats["radars"].size(); ++i) {
    const planner::Radar& r = run_->scenario.threats.radars[i];
    compare(threats["radars"][i], r.id, r.position);
    EXPECT_EQ(threats["radars"][i]["kill_radius_km"].get<double>(), r.killRadius);
  }
  for (size_t i = 0; i < threats["sams"].size(); ++i) {
    const planner::SamSite& s = run_->scenario.threats.sams[i];
    compare(threats["sams"][i], s.id, s.position);
    EXPECT_EQ(threats["sams"][i]["relative_height_km"].get<double>(), s.relativeHeight);
  }
  std::printf("the paper's 20 threats come back within %.3f mm\n", worst);
  EXPECT_LT(worst, 1.0);
  EXPECT_NEAR(worst, kThreatRoundTripMm, 0.0005);
}

}  // namespace
}  // namespace uav::geo

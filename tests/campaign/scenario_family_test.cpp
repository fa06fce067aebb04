// Generated scenario families: the same seed gives the same scenarios, each one loads, and
// free points keep out of the kill zones.
#include "campaign/scenario_family.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "campaign/portable_random.h"
#include "scenario/scenario.h"

namespace uav::campaign {
namespace {

FamilySpec family(const std::string& name, uint64_t seed) {
  FamilySpec s;
  s.family = name;
  s.seed = seed;
  s.count = 20;
  s.moves = 2;
  s.popups = 2;
  return s;
}

TEST(ScenarioFamily, TheSameSeedGivesTheSameScenarioAndAnotherSeedAnother) {
  for (const char* name : {"uniform", "clustered"}) {
    const FamilySpec a = family(name, 5), b = family(name, 6);
    EXPECT_EQ(generateScenario(a, 3).dump(), generateScenario(a, 3).dump()) << name;
    EXPECT_NE(generateScenario(a, 3).dump(), generateScenario(b, 3).dump()) << name;
    EXPECT_NE(generateScenario(a, 3).dump(), generateScenario(a, 4).dump()) << name;
  }
}

TEST(ScenarioFamily, AScenarioDoesNotDependOnHowManyAreGenerated) {
  FamilySpec few = family("uniform", 9), many = few;
  few.count = 5;
  many.count = 5000;
  // The description names the count; everything else is the same.
  auto a = generateScenario(few, 4), b = generateScenario(many, 4);
  a.erase("description");
  b.erase("description");
  EXPECT_EQ(a.dump(), b.dump());
}

// The same file on every machine: a generated scenario is compared with one checked in. Should
// the generator change on purpose, regenerate it (the test prints how) and say so in the commit.
TEST(ScenarioFamily, MatchesTheCheckedInScenarioByteForByte) {
  FamilySpec spec = family("clustered", 7);
  spec.count = 10;
  const std::string path = "tests/campaign/data/clustered-s7-00002.json";
  std::ifstream in(path);
  ASSERT_TRUE(in) << path << " missing: uavsim generate clustered --seed 7 --count 10 --moves 2 "
                  << "--popups 2 --out tests/campaign/data, keep -00002";
  std::stringstream expected;
  expected << in.rdbuf();
  EXPECT_EQ(scenarioText(generateScenario(spec, 2)), expected.str());
  // The text is the document.
  EXPECT_EQ(nlohmann::ordered_json::parse(expected.str()), generateScenario(spec, 2));
}

TEST(ScenarioFamily, EveryScenarioLoadsAndItsFreePointsKeepOutOfTheKillZones) {
  for (const char* name : {"uniform", "clustered"}) {
    FamilySpec spec = family(name, 11);
    spec.radars = 40;
    for (int i = 0; i < spec.count; ++i) {
      const auto doc = generateScenario(spec, i);
      const sim::Scenario sc = sim::parseScenario(doc.dump(), "generated");
      ASSERT_EQ(sc.threats.radars.size(), 40u);
      ASSERT_EQ(sc.threats.sams.size(), 4u);
      ASSERT_GE(sc.targets.size(), 1u);
      ASSERT_LE(sc.targets.size(), 3u);
      std::vector<planner::Vec2> free{sc.uav.start};
      for (const sim::TargetSpec& t : sc.targets) {
        free.push_back(t.position);
        for (const sim::TargetMove& m : t.moves) free.push_back(*m.to);
        EXPECT_LE(t.moves.size(), 2u);
      }
      for (const planner::Vec2& p : free)
        for (const planner::Radar& r : sc.threats.radars)
          EXPECT_GE((p - r.position).norm(), r.killRadius + 2.0 - 1e-9) << name << " " << i;
      // Pop-ups keep 5 % of the size (50 km) clear of the start and of the targets' places.
      int popups = 0;
      for (const sim::ThreatEvent& e : sc.events) {
        ASSERT_EQ(e.kind, sim::ThreatEvent::Kind::AddRadar);
        ++popups;
        for (const planner::Vec2& p : free)
          EXPECT_GE((p - e.radar.position).norm(), e.radar.killRadius + 50.0 - 1e-9);
      }
      EXPECT_LE(popups, 2);
    }
  }
}

TEST(ScenarioFamily, ClusteredThreatsStandCloserTogetherThanUniformOnes) {
  // Mean distance to the nearest other radar, over a few scenarios of each family.
  auto meanNearest = [](const char* name) {
    FamilySpec spec = family(name, 3);
    spec.radars = 60;
    double sum = 0;
    int n = 0;
    for (int i = 0; i < 5; ++i) {
      const sim::Scenario sc = sim::parseScenario(generateScenario(spec, i).dump(), "generated");
      for (const planner::Radar& a : sc.threats.radars) {
        double best = INFINITY;
        for (const planner::Radar& b : sc.threats.radars)
          if (&a != &b) best = std::min(best, (a.position - b.position).norm());
        sum += best;
        ++n;
      }
    }
    return sum / n;
  };
  EXPECT_LT(meanNearest("clustered"), 0.7 * meanNearest("uniform"));
}

TEST(ScenarioFamily, ATooDenseFieldSaysWhatCouldNotBePlaced) {
  FamilySpec spec = family("uniform", 1);
  spec.radars = 2000;
  spec.killRadiusMinKm = spec.killRadiusMaxKm = 200;
  try {
    (void)generateScenario(spec, 0);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("could not place the start"), std::string::npos)
        << e.what();
  }
}

TEST(ScenarioFamily, CheckFamilyNamesEachBadKey) {
  FamilySpec spec;
  spec.family = "gaussian";
  spec.count = 0;
  spec.targetsMin = 0;
  spec.moves = -1;
  io::json::Problems problems("x.json");
  checkFamily(spec, FamilyKeyNames::inFile("generate"), problems);
  std::string all;
  for (const std::string& p : problems.list()) all += p + "\n";
  for (const char* key :
       {"generate.family", "generate.count", "generate.targets", "generate.moves"})
    EXPECT_NE(all.find(std::string("x.json: ") + key + ":"), std::string::npos) << key << "\n"
                                                                                << all;
}

// One reader of a family's values, naming each key as a campaign file or as the options of
// `uavsim generate` do.
TEST(ScenarioFamily, ReadFamilyValueTakesTheLoadersRulesAndNamesTheKey) {
  const FamilyKeyNames file = FamilyKeyNames::inFile("generate"),
                       options = FamilyKeyNames::asOptions();
  EXPECT_EQ(file("kill_radius_km"), "generate.kill_radius_km");
  EXPECT_EQ(options("kill_radius_km"), "--kill-radius-km");
  EXPECT_EQ(options("family"), "FAMILY");
  FamilySpec spec;
  io::json::Problems problems("uavsim");
  EXPECT_TRUE(readFamilyValue("seed", 7, options("seed"), problems, spec));
  EXPECT_EQ(spec.seed, 7u);
  EXPECT_TRUE(readFamilyValue("targets", nlohmann::json::array({2, 4}), options("targets"),
                              problems, spec));
  EXPECT_EQ(spec.targetsMin, 2);
  EXPECT_EQ(spec.targetsMax, 4);
  EXPECT_TRUE(problems.empty());
  EXPECT_FALSE(readFamilyValue("seed", -1, options("seed"), problems, spec));
  EXPECT_FALSE(readFamilyValue("seed", 1.5, options("seed"), problems, spec));
  EXPECT_FALSE(readFamilyValue("size_km", std::nan(""), options("size_km"), problems, spec));
  EXPECT_FALSE(readFamilyValue("kill_radius_km", 0, file("kill_radius_km"), problems, spec));
  EXPECT_FALSE(readFamilyValue("family", "Clustered", file("family"), problems, spec));
  EXPECT_EQ(spec.seed, 7u) << "a refused value leaves the spec as it was";
  EXPECT_EQ(spec.family, "uniform");
  ASSERT_EQ(problems.size(), 5u);
  EXPECT_EQ(problems.list()[0],
            "uavsim: --seed: -1 is out of range, expected an integer in [0, 9007199254740991]");
  EXPECT_EQ(problems.list()[1],
            "uavsim: --seed: 1.5 is not an integer, expected an integer in [0, 9007199254740991]");
  EXPECT_EQ(problems.list()[2],
            "uavsim: --size-km: nan is not a finite number, expected a number in [1, 1000000]");
  EXPECT_EQ(problems.list()[3],
            "uavsim: generate.kill_radius_km: 0 is out of range, expected a number > 0");
  EXPECT_EQ(problems.list()[4],
            "uavsim: generate.family: \"Clustered\" is not allowed, expected one of "
            "\"uniform\", \"clustered\" (did you mean \"clustered\"?)");
}

TEST(PortableRandom, IsTheReferenceSplitMix64) {
  // The first outputs of SplitMix64 from seed 0 (Vigna's reference splitmix64.c).
  PortableRandom r(0);
  EXPECT_EQ(r.next(), 0xE220A8397B1DCDAFull);
  EXPECT_EQ(r.next(), 0x6E789E6AA1B965F4ull);
  for (int i = 0; i < 1000; ++i) {
    const double u = r.unit();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    const int k = r.integer(2, 4);
    ASSERT_GE(k, 2);
    ASSERT_LE(k, 4);
  }
}

}  // namespace
}  // namespace uav::campaign

// Campaign files and their expansion: every problem at once, the documented run order, shards
// that are disjoint and cover the campaign.
#include "campaign/campaign_plan.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

namespace uav::campaign {
namespace {

namespace fs = std::filesystem;

/// A temporary folder with a campaign file (and scenario copies) in it.
class CampaignFolder {
 public:
  CampaignFolder()
      : dir_(fs::temp_directory_path() /
             ("uavsim-plan-" + std::to_string(::getpid()) + "-" + std::to_string(counter_++))) {
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "s");
    fs::copy_file("scenarios/popup-threat.json", dir_ / "s/a.json");
    fs::copy_file("scenarios/target-moves-twice.json", dir_ / "s/b.json");
  }
  ~CampaignFolder() { fs::remove_all(dir_); }
  std::string write(const std::string& text) const {
    const std::string path = (dir_ / "c.json").string();
    std::ofstream(path) << text;
    return path;
  }
  fs::path dir() const { return dir_; }

 private:
  static inline int counter_ = 0;
  fs::path dir_;
};

std::string problemsOf(const std::string& text, const CampaignFolder& f) {
  try {
    (void)CampaignPlan(loadCampaign(f.write(text)));
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CampaignFile, ListsEveryProblemAtOnceWithItsPath) {
  CampaignFolder f;
  const std::string all = problemsOf(R"({
    "name": "",
    "scenarios": ["s/missing.json", "s/*.yaml"],
    "generate": {"family": "uniform", "count": 0, "radarz": 3},
    "vary": [{"key": "planner.k", "from": 0, "to": 1},
             {"key": "generate.colour", "values": [1]},
             {"key": "planner.k", "values": []}],
    "repetitions": 0,
    "keep": {"figures": true},
    "extra": 1
  })",
                                     f);
  for (const char* expected :
       {"c.json: name:", "c.json: scenarios[0]: \"s/missing.json\": no such file",
        "c.json: scenarios[1]: \"s/*.yaml\" matches no file",
        "c.json: generate.count:", "c.json: generate.radarz: unknown key",
        "c.json: vary[0]: expected \"values\", or \"from\" and \"to\"",
        "c.json: vary[1].key: \"colour\" is not a key of \"generate\"",
        "c.json: vary[2].values: expected a non-empty array",
        "c.json: repetitions:", "c.json: keep.figures: unknown key", "c.json: extra: unknown key"})
    EXPECT_NE(all.find(expected), std::string::npos) << expected << "\n---\n" << all;
}

TEST(CampaignFile, ASyntaxErrorNamesLineAndColumn) {
  CampaignFolder f;
  const std::string all = problemsOf("{\n  \"name\": \"x\",\n  \"vary\": [,]\n}", f);
  EXPECT_NE(all.find("c.json:3:"), std::string::npos) << all;
}

TEST(CampaignFile, AnOverrideTheScenarioLoaderRefusesNamesTheRunAndTheKey) {
  CampaignFolder f;
  const std::string all = problemsOf(R"({"name": "x", "scenarios": ["s/a.json"],
    "vary": [{"key": "uav.speed_km_s", "values": [0.25, -1]}, {"key": "planner.kk", "values": [1, 2]}]})",
                                     f);
  EXPECT_NE(all.find("run 000000 (s/a.json, uav.speed_km_s = 0.25, planner.kk = 1): s/a.json: "
                     "planner.kk: unknown key"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("uav.speed_km_s = -1"), std::string::npos) << all;
  EXPECT_NE(all.find("uav.speed_km_s: -1 is out of range, expected a number > 0"),
            std::string::npos)
      << all;
  // The misspelt key is reported once, not for each of the four runs.
  EXPECT_EQ(all.find("planner.kk: unknown key"), all.rfind("planner.kk: unknown key")) << all;
}

// A varied generate.* value is read as the file's "generate" is, by the family's reader: refused
// with the runs it makes, never quietly replaced by a default.
TEST(CampaignFile, AVariedFamilyValueIsCheckedAsTheFilesGenerateIs) {
  CampaignFolder f;
  const std::string all = problemsOf(R"({"name": "x",
    "generate": {"family": "uniform", "count": 2, "radars": 5, "sams": 1},
    "vary": [{"key": "generate.family", "values": ["Clustered", 3]},
             {"key": "generate.popups", "values": [101]},
             {"key": "generate.count", "values": [-1]},
             {"key": "generate.seed", "values": [1.5]}]})",
                                     f);
  const std::string runs =
      " (in the runs with generate.family = \"Clustered\", generate.popups = "
      "101, generate.count = -1, generate.seed = 1.5)";
  for (const std::string& expected :
       {"c.json: generate.family: \"Clustered\" is not allowed, expected one of \"uniform\", "
        "\"clustered\" (did you mean \"clustered\"?)" +
            runs,
        "c.json: generate.seed: 1.5 is not an integer, expected an integer in [0, "
        "9007199254740991]" +
            runs,
        "c.json: generate.count: -1 is out of range, expected an integer in [1, 1000000]" + runs,
        "c.json: generate.popups: 101 is out of range, expected an integer in [0, 100]" + runs,
        std::string("c.json: generate.family: expected one of \"uniform\", \"clustered\", got the "
                    "number 3 (in the runs with generate.family = 3, generate.popups = 101, "
                    "generate.count = -1, generate.seed = 1.5)")})
    EXPECT_NE(all.find(expected), std::string::npos) << expected << "\n---\n" << all;
}

TEST(CampaignFile, AFamilyProblemIsReportedOnceForAllTheRunsThatShareIt) {
  CampaignFolder f;
  const std::string all = problemsOf(R"({"name": "x",
    "generate": {"family": "uniform", "count": 2, "radars": 5, "sams": 1},
    "vary": [{"key": "generate.radars", "from": 0, "to": 1, "step": 0.5},
             {"key": "planner.k", "values": [0.1, 0.2, 0.3]}]})",
                                     f);
  const std::string expected =
      "c.json: generate.radars: 0.5 is not an integer, expected an "
      "integer in [0, 100000] (in the runs with generate.radars = 0.5)";
  EXPECT_NE(all.find(expected), std::string::npos) << all;
  EXPECT_EQ(all.find(expected), all.rfind(expected)) << "once, not for each k\n" << all;
  EXPECT_EQ(all.find("generate.radars = 0.0)"), std::string::npos) << all;
  EXPECT_EQ(all.find("generate.radars = 1.0)"), std::string::npos) << all;
}

// A family default that follows another key (the kill radius, 3 % to 6 % of the size) follows
// that key when it is varied.
TEST(CampaignPlan, AVariedSizeScalesTheDefaultKillRadius) {
  CampaignFolder f;
  const CampaignPlan plan(loadCampaign(f.write(R"({"name": "size",
    "generate": {"family": "uniform", "count": 1, "radars": 10, "sams": 0},
    "vary": [{"key": "generate.size_km", "values": [100, 1000]}]})")));
  ASSERT_EQ(plan.runs().size(), 2u);
  for (const RunSpec& run : plan.runs()) {
    const double size = plan.values(run)[0].get<double>();
    for (const planner::Radar& r : plan.scenario(run).threats.radars) {
      EXPECT_GE(r.killRadius, 0.03 * size - 1e-3) << size;
      EXPECT_LE(r.killRadius, 0.06 * size + 1e-3) << size;
    }
  }
}

TEST(CampaignPlan, ExpandsInTheDocumentedOrder) {
  CampaignFolder f;
  const CampaignPlan plan(loadCampaign(f.write(R"({"name": "order",
    "scenarios": ["s/*.json"],
    "generate": {"family": "uniform", "count": 2, "radars": 5, "sams": 1},
    "vary": [{"key": "planner.method", "values": ["paper", "refined"]},
             {"key": "planner.k", "from": 0, "to": 1, "step": 0.5}],
    "repetitions": 2})")));
  // 2 methods x 3 k x (2 files + 2 generated) x 2 repetitions.
  ASSERT_EQ(plan.runs().size(), 48u);
  std::vector<std::string> seen;
  for (const RunSpec& r : plan.runs()) seen.push_back(plan.describe(r));
  EXPECT_EQ(seen[0],
            "run 000000 (s/a.json, planner.method = \"paper\", planner.k = 0.0, repetition 0)");
  EXPECT_EQ(seen[1],
            "run 000001 (s/a.json, planner.method = \"paper\", planner.k = 0.0, repetition 1)");
  EXPECT_EQ(seen[2],
            "run 000002 (s/b.json, planner.method = \"paper\", planner.k = 0.0, repetition 0)");
  EXPECT_EQ(
      seen[4],
      "run 000004 (uniform-s1-00000, planner.method = \"paper\", planner.k = 0.0, repetition 0)");
  EXPECT_EQ(seen[8],
            "run 000008 (s/a.json, planner.method = \"paper\", planner.k = 0.5, repetition 0)");
  EXPECT_EQ(seen[24],
            "run 000024 (s/a.json, planner.method = \"refined\", planner.k = 0.0, repetition 0)");
  EXPECT_EQ(
      seen[47],
      "run 000047 (uniform-s1-00001, planner.method = \"refined\", planner.k = 1.0, repetition 1)");
  // The values reach the scenario.
  const sim::Scenario last = plan.scenario(plan.runs()[47]);
  EXPECT_EQ(last.planner.k, 1.0);
  EXPECT_EQ(last.planner.method, planner::Method::Refined);
  // Expanding again gives the same runs.
  const CampaignPlan again(loadCampaign(f.dir().string() + "/c.json"));
  for (size_t i = 0; i < plan.runs().size(); ++i)
    EXPECT_EQ(plan.describe(again.runs()[i]), seen[i]);
  EXPECT_EQ(plan.fingerprint(), again.fingerprint());
}

TEST(CampaignPlan, RangesGiveTidyValues) {
  CampaignFolder f;
  const CampaignPlan plan(loadCampaign(f.write(R"({"name": "r", "scenarios": ["s/a.json"],
    "vary": [{"key": "planner.k", "from": 0, "to": 1, "count": 11}]})")));
  ASSERT_EQ(plan.runs().size(), 11u);
  EXPECT_EQ(plan.values(plan.runs()[3])[0].dump(), "0.3");
  EXPECT_EQ(plan.values(plan.runs()[7])[0].dump(), "0.7");
  EXPECT_EQ(plan.values(plan.runs()[10])[0].dump(), "1.0");
}

TEST(CampaignPlan, VaryingTheFamilyGeneratesAnotherField) {
  CampaignFolder f;
  const CampaignPlan plan(loadCampaign(f.write(R"({"name": "d",
    "generate": {"family": "clustered", "count": 3, "seed": 4},
    "vary": [{"key": "generate.radars", "values": [5, 15]}]})")));
  ASSERT_EQ(plan.runs().size(), 6u);
  EXPECT_EQ(plan.scenario(plan.runs()[0]).threats.radars.size(), 5u);
  EXPECT_EQ(plan.scenario(plan.runs()[5]).threats.radars.size(), 15u);
  EXPECT_EQ(plan.sourceLabel(plan.runs()[4]), "clustered-s4-00001");
}

TEST(CampaignPlan, ShardsAreDisjointAndTogetherTheWholeCampaign) {
  CampaignFolder f;
  const CampaignPlan plan(loadCampaign(f.write(R"({"name": "s", "scenarios": ["s/*.json"],
    "vary": [{"key": "planner.k", "from": 0, "to": 1, "count": 17}]})")));
  ASSERT_EQ(plan.runs().size(), 34u);
  for (int n : {1, 2, 3, 4, 7, 34, 50}) {
    std::set<size_t> all;
    size_t total = 0;
    for (int i = 0; i < n; ++i) {
      for (const RunSpec& r : plan.shard(i, n)) {
        EXPECT_TRUE(all.insert(r.index).second) << "run " << r.index << " in two shards of " << n;
        EXPECT_EQ(int(r.index % size_t(n)), i);
        ++total;
      }
    }
    EXPECT_EQ(total, plan.runs().size()) << n;
    EXPECT_EQ(all.size(), plan.runs().size()) << n;
  }
}

TEST(CampaignPlan, TheFingerprintFollowsTheScenarioFiles) {
  CampaignFolder f;
  const std::string path = f.write(R"({"name": "p", "scenarios": ["s/a.json"]})");
  const std::string before = CampaignPlan(loadCampaign(path)).fingerprint();
  std::ofstream(f.dir() / "s/a.json", std::ios::app) << "\n";
  EXPECT_NE(CampaignPlan(loadCampaign(path)).fingerprint(), before);
}

TEST(SetAtPath, SetsCreatesAndExplainsWhatItCannot) {
  nlohmann::ordered_json doc =
      nlohmann::ordered_json::parse(R"({"a": {"b": 1}, "list": [{"x": 1}, {"x": 2}]})");
  EXPECT_EQ(setAtPath(doc, "a.b", 2), "");
  EXPECT_EQ(setAtPath(doc, "new.deep", "v"), "");
  EXPECT_EQ(setAtPath(doc, "list.1.x", 5), "");
  EXPECT_EQ(doc.dump(), R"({"a":{"b":2},"list":[{"x":1},{"x":5}],"new":{"deep":"v"}})");
  EXPECT_EQ(setAtPath(doc, "list.2.x", 5), "list has 2 elements: no index 2");
  EXPECT_EQ(setAtPath(doc, "list.x", 5), "list is an array: expected an index, got \"x\"");
  EXPECT_EQ(setAtPath(doc, "a.b.c", 5), "a.b is not an object: cannot set \"c\" in it");
}

}  // namespace
}  // namespace uav::campaign

namespace uav::campaign {
namespace {

// The campaigns shipped in campaigns/ load, and the one the issue asks for is what it says.
TEST(ShippedCampaigns, LoadAndKMethodDensityVariesAllThreeOverAtLeast500Runs) {
  size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator("campaigns")) {
    if (e.path().extension() != ".json") continue;
    ++files;
    EXPECT_NO_THROW((void)CampaignPlan(loadCampaign(e.path().string()))) << e.path();
  }
  EXPECT_GE(files, 2u);
  const CampaignPlan plan(loadCampaign("campaigns/k-method-density.json"));
  EXPECT_GE(plan.runs().size(), 500u);
  std::set<std::string> keys;
  for (const VariedParameter& p : plan.spec().vary) keys.insert(p.key);
  EXPECT_EQ(keys, (std::set<std::string>{"planner.k", "planner.method", "generate.radars"}));
}

}  // namespace
}  // namespace uav::campaign

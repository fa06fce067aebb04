// Mutation fuzzing of scenario files: whatever a file holds, loading either gives a valid
// scenario or an InputError naming the problems; never another exception, a crash or a hang.
// A file that loads is then run for a few steps.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "scenario/scenario.h"
#include "sim/world.h"

namespace uav::sim {
namespace {

using Json = nlohmann::json;

class Mutator {
 public:
  explicit Mutator(uint64_t seed) : rng_(seed) {}

  void mutate(Json& j) {
    std::vector<Json*> nodes;
    collect(j, nodes);
    Json& n = *nodes[rng_() % nodes.size()];
    switch (rng_() % 9) {
      case 0:
        n = nullptr;
        break;
      case 1:
        n = "text";
        break;
      case 2:
        n = -1e300;
        break;
      case 3:
        n = 1e300;
        break;
      case 4:
        n = Json::array({1, 2, 3});
        break;
      case 5:
        n = Json::object({{"unexpected", true}});
        break;
      case 6:
        n = 0;
        break;
      case 7:
        if (n.is_number()) n = n.get<double>() * -3.7;
        break;
      case 8:
        if (n.is_object() && !n.empty()) n.erase(n.begin());
        if (n.is_array() && !n.empty()) n.erase(n.begin());
        break;
    }
  }

 private:
  void collect(Json& j, std::vector<Json*>& out) {
    out.push_back(&j);
    if (j.is_structured())
      for (auto& child : j) collect(child, out);
  }
  std::mt19937_64 rng_;
};

TEST(ScenarioFuzz, MutatedFilesLoadOrFailCleanly) {
  int loaded = 0, rejected = 0;
  for (const char* file : {"scenarios/paper-fig4.json", "scenarios/popup-threat.json",
                           "scenarios/target-moves-twice.json"}) {
    std::ifstream in(file);
    const Json original = Json::parse(in);
    for (uint64_t seed = 1; seed <= 150; ++seed) {
      Mutator m(seed);
      Json j = original;
      for (uint64_t i = 0; i <= seed % 3; ++i) m.mutate(j);
      try {
        Scenario sc = parseScenario(j.dump(), "fuzz.json");
        ++loaded;
        World w(std::move(sc));
        for (int s = 0; s < 20 && !w.done(); ++s) w.step();
      } catch (const uav::io::InputError& e) {
        ++rejected;
        ASSERT_FALSE(e.problems().empty());
        for (const std::string& p : e.problems()) EXPECT_EQ(p.rfind("fuzz.json", 0), 0u) << p;
      } catch (const std::exception& e) {
        ADD_FAILURE() << file << " seed " << seed << ": unexpected " << e.what() << "\n"
                      << j.dump();
      }
    }
  }
  EXPECT_GT(loaded, 20);
  EXPECT_GT(rejected, 100);
}

}  // namespace
}  // namespace uav::sim

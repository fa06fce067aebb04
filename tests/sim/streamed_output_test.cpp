// Outputs written piece by piece: the JSON stream against nlohmann's dump, the atomic file
// writer's whole-or-nothing guarantee, plans.json byte for byte as the document it replaced,
// and the ceiling on a scenario's events.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "io/atomic_file.h"
#include "planner/planner.h"
#include "scenario/scenario.h"
#include "sim/json_report.h"
#include "sim/json_stream.h"
#include "sim/summary.h"
#include "sim/world.h"

namespace uav::sim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("uavsim-streamed-output-test-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Gives `v` to the writer opened `depth` levels deep (objects and arrays opened and closed by
// hand down to that depth, whole values below it).
void streamValue(JsonStreamWriter& out, const json& v, int depth) {
  if (depth > 0 && v.is_object()) {
    out.beginObject();
    for (const auto& [k, child] : v.items()) {
      out.key(k);
      streamValue(out, child, depth - 1);
    }
    out.end();
  } else if (depth > 0 && v.is_array()) {
    out.beginArray();
    for (const json& child : v) streamValue(out, child, depth - 1);
    out.end();
  } else {
    out.value(v);
  }
}

std::string streamed(const json& v, int depth, int indent) {
  std::string text;
  JsonStreamWriter out([&text](std::string_view piece) { text += piece; }, indent);
  streamValue(out, v, depth);
  return text;
}

TEST(JsonStreamWriter, WritesWhatDumpWritesAtEveryIndentAndDepth) {
  const json doc = json::parse(R"({
    "b": {}, "a": [], "c": [1, [2, {}], {"x": [], "w": [[]]}],
    "d": "two\nlines, \"quoted\", caf\u00e9 \\ tab\t", "e": null, "f": 1.5e300, "g": -0.0,
    "h": true, "i": {"z": {"y": [[], {}, [3.25]]}}, "j": 12345678901234, "k": [{"a": {"b": []}}]
  })");
  for (int indent : {-1, 0, 1, 2, 4}) {
    for (int depth = 0; depth <= 6; ++depth) {
      EXPECT_EQ(streamed(doc, depth, indent), doc.dump(indent))
          << "indent " << indent << ", depth " << depth;
    }
  }
  for (const json& small : {json::object(), json::array(), json(7), json("s")})
    EXPECT_EQ(streamed(small, 1, 2), small.dump(2));
}

TEST(JsonStreamWriter, RefusesKeysOutOfOrderAndMisplacedCalls) {
  std::string text;
  JsonStreamWriter out([&text](std::string_view piece) { text += piece; });
  out.beginObject();
  out.key("b");
  out.value(1);
  // A document's keys are sorted: "a" after "b" would not be what dump() writes.
  EXPECT_THROW(out.key("a"), std::logic_error);
  EXPECT_THROW(out.key("b"), std::logic_error);
  EXPECT_THROW(out.value(2), std::logic_error) << "a value in an object needs a key";
  out.key("c");
  EXPECT_THROW(out.key("d"), std::logic_error) << "two keys in a row";
  EXPECT_THROW(out.end(), std::logic_error) << "a key without its value";
  out.value(3);
  out.end();
  EXPECT_THROW(out.end(), std::logic_error) << "nothing open";
  EXPECT_EQ(text, R"({"b":1,"c":3})");
}

TEST(AtomicFileWriter, WritesManyPiecesIntoOneFileThatAppearsOnlyOnCommit) {
  const fs::path dir = scratch("pieces");
  const fs::path path = dir / "big.txt";
  std::string expected;
  {
    io::AtomicFileWriter file(path.string());
    // Past the 1 MiB buffer several times, in pieces small and large.
    for (int i = 0; i < 40000; ++i) {
      const std::string piece =
          std::to_string(i) + (i % 1000 == 0 ? std::string(300000, 'x') : ",");
      file.write(piece);
      expected += piece;
    }
    EXPECT_FALSE(fs::exists(path)) << "the file appears only when whole";
    file.commit();
  }
  EXPECT_EQ(readAll(path), expected);
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename(), "big.txt") << "nothing else is left behind";
  fs::remove_all(dir);
}

TEST(AtomicFileWriter, AWriterNotCommittedLeavesTheOldFileAndNothingElse) {
  const fs::path dir = scratch("abandoned");
  const fs::path path = dir / "plans.json";
  std::ofstream(path) << "old";
  try {
    io::AtomicFileWriter file(path.string());
    file.write(std::string(3 << 20, 'n'));
    throw std::runtime_error("the content could not be made");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(readAll(path), "old");
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename(), "plans.json") << "no temporary is left behind";

  io::AtomicFileWriter replacing(path.string());
  replacing.write("new");
  replacing.commit();
  EXPECT_EQ(readAll(path), "new");
  EXPECT_THROW(replacing.write("more"), io::OutputError) << "a committed writer is spent";
  fs::remove_all(dir);
}

TEST(AtomicFileWriter, NamesTheFileItCannotWrite) {
  const fs::path dir = scratch("folder");
  try {
    io::AtomicFileWriter file(dir.string());
    FAIL() << "a folder is not a file";
  } catch (const io::OutputError& e) {
    EXPECT_EQ(std::string(e.what()), dir.string() + ": is a folder, expected a file");
  }
  try {
    io::AtomicFileWriter file("/dev/full");
    file.write(std::string(2 << 20, 'f'));
    file.commit();
    FAIL() << "/dev/full takes nothing";
  } catch (const io::OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/full: write failed"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

// plans.json, written plan by plan, is the document it was built as before, byte for byte: on
// every shipped scenario (the paper's among them), with and without the final roadmap.
TEST(PlansJson, StreamedFileIsTheDocumentByteForByte) {
  const fs::path dir = scratch("plans");
  for (const char* name : {"paper-fig4", "popup-threat", "k-change", "target-moves-twice"}) {
    World w(loadScenario(std::string("scenarios/") + name + ".json"));
    w.run();
    const fs::path path = dir / (std::string(name) + ".json");
    writePlansJson(w, path.string());
    EXPECT_EQ(readAll(path), plansJson(w).dump() + "\n") << name;
    writePlansJson(w, path.string(), false);
    const std::string without = readAll(path);
    EXPECT_EQ(without, plansJson(w, false).dump() + "\n") << name;
    const json j = json::parse(without);
    EXPECT_FALSE(j.contains("final_roadmap")) << name;
    EXPECT_EQ(j.at("plans").size(), w.recording().replans.size()) << name;
  }
  fs::remove_all(dir);
}

TEST(PlansJson, RunOutputsLeaveTheFinalRoadmapOutOnRequest) {
  const fs::path dir = scratch("run-outputs");
  World w(loadScenario("scenarios/k-change.json"));
  w.run();
  RunOutputOptions options;
  options.finalRoadmap = false;
  writeRunOutputs(w, dir.string(), options);
  EXPECT_EQ(readAll(dir / "plans.json"), plansJson(w, false).dump() + "\n");
  writeRunOutputs(w, dir.string());
  EXPECT_EQ(json::parse(readAll(dir / "plans.json")).at("final_roadmap").at("edges").size(),
            w.planner().roadmap().edges.size());
  fs::remove_all(dir);
}

TEST(RoadmapJson, StreamedRoadmapIsTheDocumentCompactAndIndented) {
  const Scenario sc = loadScenario("scenarios/paper-fig4.json");
  const planner::Planner planner(sc.threats, sc.planner);
  for (int indent : {-1, 2}) {
    std::string text;
    JsonStreamWriter out([&text](std::string_view piece) { text += piece; }, indent);
    writeRoadmapJson(out, planner);
    EXPECT_EQ(text, roadmapJson(planner).dump(indent)) << "indent " << indent;
  }
}

// The paper scenario with `count` set_k events, one a step.
std::string paperWithEvents(size_t count) {
  std::ifstream in("scenarios/paper-fig4.json");
  json j = json::parse(in);
  for (size_t i = 0; i < count; ++i)
    j["events"].push_back({{"at_s", 4.0 * double(i)}, {"type", "set_k"}, {"k", i % 2 ? 0.3 : 0.7}});
  return j.dump();
}

TEST(ScenarioLimits, TenThousandEventsLoadAndOneMoreIsRefusedNamingEventsAndTheCeiling) {
  EXPECT_EQ(parseScenario(paperWithEvents(10000), "many.json").events.size(), 10000u);
  try {
    parseScenario(paperWithEvents(10001), "many.json");
    FAIL() << "10,001 events load";
  } catch (const uav::io::InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u) << e.what();
    EXPECT_EQ(e.problems()[0],
              "many.json: events: 10001 events, more than the 10000 a scenario may hold "
              "(docs/scenario-format.md, \"Limits\")");
  }
}

}  // namespace
}  // namespace uav::sim

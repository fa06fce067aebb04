// Fuzz target: the scenario loader, bytes in. Whatever the bytes, parseScenario gives a valid
// scenario or an InputError whose every problem names the file; nothing else escapes. A
// scenario that loads is run for a few steps (what loads must also fly).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "fuzz_check.h"
#include "scenario/scenario.h"
#include "sim/world.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace uav::sim;
  namespace planner = uav::planner;
  const std::string text(reinterpret_cast<const char*>(data), size);
  Scenario sc;
  try {
    // A small threat limit: an input of a few kB cannot hold more, and the limit's own message
    // is then reachable too.
    sc = parseScenario(text, "fuzz.json", ScenarioLimits{64});
  } catch (const uav::io::InputError& e) {
    FUZZ_CHECK(!e.problems().empty(), "an InputError without problems");
    for (const std::string& p : e.problems())
      FUZZ_CHECK(p.rfind("fuzz.json", 0) == 0, "a problem not naming the file: %s", p.c_str());
    return 0;
  }
  // Loaded: what the loader promises holds.
  FUZZ_CHECK(!sc.targets.empty(), "a scenario without targets loaded");
  FUZZ_CHECK(sc.sim.dt > 0.0 && std::isfinite(sc.sim.dt), "dt %g", sc.sim.dt);
  FUZZ_CHECK(sc.planner.k >= 0.0 && sc.planner.k <= 1.0, "k %g", sc.planner.k);
  FUZZ_CHECK(!sc.threats.inKillZone(sc.uav.start), "the start inside a kill zone loaded");
  // Budgets a file may legitimately ask for (10^6 RRT* iterations, 4e6 grid cells: a minute a
  // plan) are capped, so that the fuzzer spends its time on logic rather than on budgets.
  sc.planner.rrtstar.iterations = std::min<size_t>(sc.planner.rrtstar.iterations, 500);
  const planner::Rect& r = sc.threats.battlefield;
  sc.planner.grid.cellKm = std::max(sc.planner.grid.cellKm, std::max(r.width(), r.height()) / 64);
  World w(sc);
  for (int i = 0; i < 20 && !w.done(); ++i) w.step();
  FUZZ_CHECK(w.time() >= 0.0, "time %g", w.time());
  return 0;
}

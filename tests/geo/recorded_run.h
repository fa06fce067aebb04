#pragma once
// A scenario run as `uavsim run` runs it, its folder written and read back for export.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "geo/run_record.h"
#include "sim/world.h"

namespace uav::test {

/// Runs the scenario file (or text), writes its outputs into a fresh temporary folder and
/// reads them back; the folder is removed.
inline geo::RunRecord recordRun(const std::string& scenarioText, const std::string& tag) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("uavsim-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "scenario.json") << scenarioText;
  sim::World w(sim::loadScenario((dir / "scenario.json").string()));
  w.run();
  // As uavsim run writes it: summary.json records scenario.json's fingerprint.
  geo::writeRunRecord(w, dir.string(), scenarioText);
  geo::RunRecord run = geo::loadRunRecord(dir.string());
  fs::remove_all(dir);
  return run;
}

inline std::string fileText(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// The paper scenario (scenarios/paper-fig4.json, origin 18 S, 20 E), run and read back.
inline geo::RunRecord paperRun() {
  return recordRun(fileText("scenarios/paper-fig4.json"), "paper");
}

}  // namespace uav::test

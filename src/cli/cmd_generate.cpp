// `uavsim generate FAMILY --out DIR --count N --seed S`: a seeded random scenario family written
// as ordinary scenario files, FAMILY-sSEED-00000.json, ... (docs/campaigns.md).
#include <charconv>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "campaign/scenario_family.h"
#include "cli/commands.h"
#include "cli/option_checks.h"
#include "io/atomic_file.h"
#include "scenario/scenario.h"

namespace uav::cli {

namespace {

/// The options that set a family's keys (docs/campaigns.md: "option (campaign key)").
const std::vector<std::pair<std::string, std::string>>& familyOptionHelp() {
  static const std::vector<std::pair<std::string, std::string>> help{
      {"seed", "Seed of the family, 0 .. 2^53 - 1 (default 1)"},
      {"count", "Scenarios to write (default 10)"},
      {"size_km", "Side of the square battlefield, km (default 1000)"},
      {"radars", "Radars per scenario (default 20)"},
      {"sams", "SAM sites per scenario (default 4)"},
      {"kill_radius_km", "Radar kill radius MIN,MAX in km (default 3 % to 6 % of the size)"},
      {"targets", "Targets per scenario MIN,MAX, 1..5 (default 1,3)"},
      {"moves", "Moves per target, at most (default 1)"},
      {"popups", "Pop-up radars per mission (default 0)"},
      {"method", "planner.method of the scenarios (default: none, paper)"},
  };
  return help;
}

/// A number typed on the command line as the JSON value it stands for ("nan" and "inf" too,
/// so that the family's reader names them); anything else stays a string.
nlohmann::json typedValue(const std::string& text) {
  const char* begin = text.c_str() + (text.rfind('+', 0) == 0 ? 1 : 0);
  const char* end = text.c_str() + text.size();
  if (begin == end) return text;
  int64_t n = 0;
  if (auto r = std::from_chars(begin, end, n); r.ec == std::errc() && r.ptr == end) return n;
  uint64_t u = 0;
  if (auto r = std::from_chars(begin, end, u); r.ec == std::errc() && r.ptr == end) return u;
  double x = 0;
  if (auto r = std::from_chars(begin, end, x); r.ptr == end) {
    if (r.ec == std::errc()) return x;
    if (r.ec == std::errc::result_out_of_range) return std::numeric_limits<double>::infinity();
  }
  return text;
}

/// An option's text as the value of family key `key`: "MIN,MAX" is [MIN, MAX] for the ranges;
/// names stay strings.
nlohmann::json optionValue(const std::string& key, const std::string& text) {
  if (key == "method") return text;
  const size_t comma = text.find(',');
  if ((key == "kill_radius_km" || key == "targets") && comma != std::string::npos)
    return {typedValue(text.substr(0, comma)), typedValue(text.substr(comma + 1))};
  return typedValue(text);
}

}  // namespace

Runner addGenerateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "generate", "Write a seeded random scenario family: the same seed, the same files");
  struct Options {
    std::string family;
    std::map<std::string, std::optional<std::string>> given;  ///< family key -> the option's text
    std::string out;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  const campaign::FamilyKeyNames names = campaign::FamilyKeyNames::asOptions();
  cmd->add_option("family", opt->family, "uniform or clustered threat fields")
      ->required()
      ->type_name("FAMILY");
  addPathOption(*cmd, "--out", opt->out, "Output folder (created if missing)", "a folder")
      ->required();
  // Taken as text and read by the family's own reader, as a campaign file's "generate" is.
  for (const auto& [key, help] : familyOptionHelp())
    cmd->add_option(names(key), opt->given[key], help);
  cmd->add_flag("--quiet", opt->quiet, "Print nothing on success");

  return [opt, names]() {
    campaign::FamilySpec spec;
    io::json::Problems problems("uavsim");
    campaign::readFamilyValue("family", opt->family, names("family"), problems, spec);
    for (const std::string& key : campaign::familyKeys()) {
      const auto given = opt->given.find(key);
      if (given != opt->given.end() && given->second)
        campaign::readFamilyValue(key, optionValue(key, *given->second), names(key), problems,
                                  spec);
    }
    if (problems.empty()) campaign::checkFamily(spec, names, problems);
    // Every scenario is generated and loaded back before the first is written: a family too
    // dense to place its targets in leaves no files behind.
    for (int i = 0; problems.empty() && i < spec.count; ++i) {
      try {
        (void)sim::parseScenario(campaign::generateScenario(spec, i).dump(),
                                 campaign::scenarioName(spec, i));
      } catch (const io::InputError& e) {
        for (const std::string& p : e.problems()) problems.addGeneral(p);
      } catch (const std::exception& e) {
        problems.addGeneral(e.what());
      }
    }
    if (!problems.empty()) throw io::InputError(problems.list());
    io::ensureDirectory(opt->out);
    for (int i = 0; i < spec.count; ++i) {
      io::writeFileAtomically(opt->out + "/" + campaign::scenarioName(spec, i) + ".json",
                              campaign::scenarioText(campaign::generateScenario(spec, i)));
    }
    if (!opt->quiet)
      std::cout << "wrote " << spec.count << " " << spec.family << " scenarios to " << opt->out
                << "/" << campaign::scenarioName(spec, 0) << ".json ...\n";
    return int(kOk);
  };
}

}  // namespace uav::cli

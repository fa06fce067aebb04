#pragma once
/// Seeded random scenario families (`uavsim generate`, a campaign's "generate" source): threat
/// fields, SAM sites, targets with moves and pop-up radars, written as ordinary scenario JSON.
/// The same family, seed and index give the same scenario on every machine (docs/campaigns.md).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/json_reader.h"

namespace uav::campaign {

struct FamilySpec {
  std::string family = "uniform";  ///< "uniform" or "clustered"
  uint64_t seed = 1;
  int count = 10;         ///< scenarios in the family
  double sizeKm = 1000;   ///< the battlefield is [0, size] x [0, size] km
  int radars = 20;
  int sams = 4;
  double killRadiusMinKm = 0;  ///< 0 = 3 % of the size
  double killRadiusMaxKm = 0;  ///< 0 = 6 % of the size
  int targetsMin = 1;
  int targetsMax = 3;
  int moves = 1;   ///< each target moves up to this many times
  int popups = 0;  ///< radars that appear during the mission
  std::string method;  ///< planner.method of the scenarios; empty = the loader's default
};

/// The family names the generator knows, for option checks and messages.
const std::vector<std::string>& familyNames();

/// Reports every problem of a spec ("PATH.radars: expected ..."), the keys named as in the
/// campaign file (and as the options of `uavsim generate`).
void checkFamily(const FamilySpec& spec, const std::string& path, sim::json::Problems& problems);

/// Reads a spec from a JSON object (a campaign file's "generate"), reporting every problem
/// (types, ranges, unknown keys) and then checking it as checkFamily does.
FamilySpec familyFromJson(sim::json::ObjectReader& reader);

/// The spec as JSON, the inverse of familyFromJson (recorded in campaign.json).
nlohmann::json familyToJson(const FamilySpec& spec);

/// The name of scenario `index`: "uniform-s1-00007".
std::string scenarioName(const FamilySpec& spec, int index);

/// Scenario `index` of the family as scenario-file JSON. Free points (start, targets, their
/// moves) lie at least 2 km outside every kill zone; coordinates are rounded to metres.
/// Throws std::runtime_error when the field is too dense to place them.
nlohmann::ordered_json generateScenario(const FamilySpec& spec, int index);

/// A scenario document as a file people read: two-space indents, each array of numbers (a
/// point) on one line, numbers in their shortest form (1000, not 1000.0).
std::string scenarioText(const nlohmann::ordered_json& doc);

}  // namespace uav::campaign

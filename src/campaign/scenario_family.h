#pragma once
/// Seeded random scenario families (`uavsim generate`, a campaign's "generate" source): threat
/// fields, SAM sites, targets with moves and pop-up radars, written as ordinary scenario JSON.
/// The same family, seed and index give the same scenario on every machine (docs/campaigns.md).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/json/json_reader.h"

namespace uav::campaign {

struct FamilySpec {
  std::string family = "uniform";  ///< "uniform" or "clustered"
  uint64_t seed = 1;
  int count = 10;        ///< scenarios in the family
  double sizeKm = 1000;  ///< the battlefield is [0, size] x [0, size] km
  int radars = 20;
  int sams = 4;
  double killRadiusMinKm = 0;  ///< 0 = 3 % of the size
  double killRadiusMaxKm = 0;  ///< 0 = 6 % of the size
  int targetsMin = 1;
  int targetsMax = 3;
  int moves = 1;       ///< each target moves up to this many times
  int popups = 0;      ///< radars that appear during the mission
  std::string method;  ///< planner.method of the scenarios; empty = the loader's default
};

/// The family names the generator knows, for option checks and messages.
const std::vector<std::string>& familyNames();

/// The keys of a family ("family", "seed", "count", ...), in the order of docs/campaigns.md.
const std::vector<std::string>& familyKeys();

/// The largest seed: 2^53 - 1, the largest whole number that every JSON reader holds exactly, so
/// that the seed recorded in a file is the seed used.
inline constexpr int64_t kMaxSeed = (int64_t(1) << 53) - 1;

/// How messages name a family's keys: by their JSON path in a campaign file ("generate.count"),
/// or as the options of `uavsim generate` ("--count", "--size-km"; FAMILY for "family").
class FamilyKeyNames {
 public:
  static FamilyKeyNames inFile(std::string path);
  static FamilyKeyNames asOptions();
  std::string operator()(const std::string& key) const;

 private:
  std::string path_;
  bool options_ = false;
};

/// Reads the value of the family key `key` into `spec` by the scenario loader's rules (a number
/// where a number is meant, whole where it counts, within its range; a name among the known
/// ones), reporting a problem under `name`, in the loader's words ("NAME: -1 is out of range,
/// expected an integer in [1, 1000000]"). Returns false on a problem. The one check of a
/// family's values: a campaign file's "generate" object, its varied generate.* values and the
/// options of `uavsim generate` all go through it.
bool readFamilyValue(const std::string& key, const nlohmann::json& value, const std::string& name,
                     io::json::Problems& problems, FamilySpec& spec);

/// Reports every problem of a spec, the checks across keys among them (a kill radius beyond a
/// quarter of the size), each key named by `names`.
void checkFamily(const FamilySpec& spec, const FamilyKeyNames& names, io::json::Problems& problems);

/// Reads a spec from a JSON object (a campaign file's "generate"), reporting every problem
/// (types, ranges, unknown keys, with readFamilyValue) and then checking it as checkFamily does.
FamilySpec familyFromJson(io::json::ObjectReader& reader);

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

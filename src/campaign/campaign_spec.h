#pragma once
/// A campaign file (docs/campaigns.md): which scenarios, which parameters to vary over which
/// values, how many repetitions and which outputs to keep. Loaded with the scenario loader's
/// care: every problem is listed at once, as a io::InputError (exit status 2).
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "campaign/scenario_family.h"

namespace uav::campaign {

/// One varied parameter: a key and the values it takes, in the file's order.
struct VariedParameter {
  /// A dotted path into the scenario JSON ("planner.k", "uav.speed_km_s",
  /// "threats.radars.0.kill_radius_km": a number picks an array element), or
  /// "generate.KEY" for a key of the generated family ("generate.radars").
  std::string key;
  std::vector<nlohmann::json> values;
  bool ofFamily() const { return key.rfind("generate.", 0) == 0; }
};

/// What each run keeps besides its summary.json.
struct KeptOutputs {
  bool track = false;    ///< track.csv
  bool plans = false;    ///< plans.json
  int figuresFirst = 0;  ///< figure.png and leg-N.png for the runs 0 .. N-1 of the campaign
  bool figuresOfFailures = false;  ///< ... and for every run whose outcome is not all_targets_hit
};

/// A scenario file of the campaign.
struct ScenarioFile {
  std::string
      label;  ///< as written (or matched) relative to the campaign file: the same on every machine
  std::string path;  ///< where to read it from here
};

struct CampaignSpec {
  std::string name;
  std::string description;
  std::string sourcePath;                   ///< the campaign file, for messages
  std::vector<ScenarioFile> scenarioFiles;  ///< "scenarios", each glob's matches sorted
  std::optional<FamilySpec> family;         ///< "generate"
  std::vector<VariedParameter> vary;        ///< in the file's order: the first varies slowest
  int repetitions = 1;
  KeptOutputs keep;
  nlohmann::json document;  ///< the file as read, recorded in DIR/campaign.json
};

/// The most runs a campaign may expand to: beyond it, a typo in a range is the likelier cause.
inline constexpr size_t kMaxRuns = 10000000;

/// Loads and validates a campaign file. Relative scenario paths and globs are relative to the
/// campaign file's folder. Throws io::InputError listing every problem.
CampaignSpec loadCampaign(const std::string& path);

/// The same from JSON text; `sourcePath` names the file in messages and anchors relative paths.
CampaignSpec parseCampaign(const std::string& text, const std::string& sourcePath);

}  // namespace uav::campaign

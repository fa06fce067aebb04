#pragma once
/// A campaign expanded into its runs, in the documented order (docs/campaigns.md): the varied
/// parameters as an odometer (the first slowest, the last fastest), within each combination the
/// scenario files in order and then the generated family's scenarios 0 .. count-1, within each
/// scenario the repetitions. Run i is the same run on every machine and in every shard.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "campaign/campaign_spec.h"
#include "scenario/scenario.h"

namespace uav::campaign {

struct RunSpec {
  size_t index = 0;
  std::string id;          ///< the index, zero-padded: the run's folder under DIR/runs/
  size_t combination = 0;  ///< which combination of the varied values
  int fileIndex = -1;      ///< into the campaign's scenario files, or -1 for a generated one
  int familyIndex = -1;    ///< the generated scenario's index in its family
  int repetition = 0;
};

class CampaignPlan {
 public:
  /// Expands the campaign and builds every run's scenario once, so that every problem (a bad
  /// file, an override the loader refuses, a family too dense to place targets in) is reported
  /// before any run starts. Throws io::InputError listing them (at most 100).
  explicit CampaignPlan(CampaignSpec spec);

  const CampaignSpec& spec() const { return spec_; }
  const std::vector<RunSpec>& runs() const { return runs_; }
  /// A hash of the campaign file and the text of every scenario file: a folder holding runs of
  /// another campaign (or of an edited one) is refused rather than mixed with this one.
  const std::string& fingerprint() const { return fingerprint_; }

  /// The varied values of a run, one per parameter, in the file's order.
  const std::vector<nlohmann::json>& values(const RunSpec& run) const;
  /// The run's scenario source: the file's label or the family's scenario name.
  std::string sourceLabel(const RunSpec& run) const;
  /// "run 000012 (../scenarios/paper-fig4.json, planner.k = 0.3)", for messages.
  std::string describe(const RunSpec& run) const;
  /// The run's scenario: the file or generated scenario with the varied values applied.
  sim::Scenario scenario(const RunSpec& run) const;

  /// The runs of shard `shard` of `shards` (0-based): every shards-th run from the shard-th,
  /// so that each shard gets a like mix of the campaign.
  std::vector<RunSpec> shard(int shard, int shards) const;

  /// Written to DIR/campaign.json: name, fingerprint, run count, parameters, the file.
  nlohmann::json record() const;

 private:
  nlohmann::ordered_json scenarioJson(const RunSpec& run) const;
  /// The family with a combination's generate.* values applied (built once per combination);
  /// a value the family's reader refuses is added to `problems`.
  FamilySpec buildFamily(size_t combination, io::json::Problems& problems) const;

  CampaignSpec spec_;
  std::vector<nlohmann::ordered_json> files_;  ///< each scenario file, parsed
  std::vector<std::vector<nlohmann::json>> combinations_;
  std::vector<FamilySpec> families_;  ///< one per combination, when the campaign generates
  std::vector<RunSpec> runs_;
  std::string fingerprint_;
};

/// Sets the value at a dotted path ("planner.k", "threats.radars.0.kill_radius_km") in a
/// scenario document, creating missing objects on the way. Returns an empty string, or why
/// the path cannot be set (an index past an array's end, a number into a non-array).
std::string setAtPath(nlohmann::ordered_json& doc, const std::string& dottedPath,
                      const nlohmann::json& value);

}  // namespace uav::campaign

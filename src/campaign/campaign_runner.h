#pragma once
/// Runs a campaign's runs (or one shard of them) on N worker processes into DIR/runs/<id>/,
/// restartably: a run whose summary.json is whole and of this campaign is skipped, any other
/// is (re)done. summary.json is written last, atomically, so its presence marks a finished run.
#include <cstddef>
#include <functional>
#include <string>

#include "campaign/campaign_plan.h"

namespace uav::campaign {

struct CampaignOptions {
  std::string outDir;
  int jobs = 1;   ///< worker processes (forked; this process only watches them)
  int shard = 0;  ///< 0-based
  int shards = 1;
  bool progress = false;  ///< a progress line on stderr, redrawn in place
};

struct CampaignTotals {
  size_t runs = 0;        ///< in the shard
  size_t skipped = 0;     ///< finished by an earlier invocation
  size_t done = 0;        ///< run now (including failed missions)
  size_t failed = 0;      ///< of those, missions whose outcome is not all_targets_hit
  size_t errors = 0;      ///< runs that could not be run (an exception, a worker that died)
  double seconds = 0.0;   ///< wall time
  int interruptedBy = 0;  ///< SIGINT or SIGTERM when stopped early, else 0
};

/// Checks DIR (a folder of this campaign or a new one: another campaign's is refused with
/// io::OutputError), writes DIR/campaign.json, and runs the shard's unfinished runs.
/// `interrupted` is polled between runs and steps, in the workers and in this process (which
/// passes a signal it alone received on to them): a run cut short leaves no summary.
CampaignTotals runCampaign(const CampaignPlan& plan, const CampaignOptions& options,
                           const std::function<int()>& interrupted);

/// The summary.json of a finished run of this campaign in `runDir`, or null when there is
/// none (missing, unreadable, of another campaign or run).
nlohmann::json finishedSummary(const CampaignPlan& plan, const RunSpec& run,
                               const std::string& runDir);

}  // namespace uav::campaign

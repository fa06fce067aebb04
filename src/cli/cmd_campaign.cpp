// `uavsim campaign CAMPAIGN --out DIR [--jobs N] [--shard I/N]`: every run of a campaign file,
// on N worker processes, restartably (docs/campaigns.md).
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <thread>

#include "campaign/campaign_plan.h"
#include "campaign/campaign_runner.h"
#include "campaign/progress_line.h"
#include "cli/commands.h"
#include "cli/interrupt.h"

namespace uav::cli {

Runner addCampaignCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "campaign", "Run every mission of a campaign file into DIR/runs/<id>/ (resumable)");
  struct Options {
    std::string campaign;
    std::string out;
    int jobs = int(std::max(1u, std::thread::hardware_concurrency()));
    std::string shard = "0/1";
    bool quiet = false;
    bool progress = false;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("campaign", opt->campaign, "Campaign JSON file")->required();
  cmd->add_option("--out", opt->out, "Output folder (created if missing; resumed if it holds runs)")
      ->required();
  cmd->add_option("--jobs", opt->jobs, "Worker processes (default: the number of cores)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--shard", opt->shard,
                  "I/N: run only the I-th (0-based) of N disjoint slices: runs I, I+N, I+2N, ...");
  cmd->add_flag("--quiet", opt->quiet, "Print nothing on success");
  cmd->add_flag("--progress", opt->progress,
                "Progress line on stderr even when it is not a terminal");

  return [opt]() {
    int shard = 0, shards = 1;
    char slash = 0, rest = 0;
    if (std::sscanf(opt->shard.c_str(), "%d%c%d%c", &shard, &slash, &shards, &rest) != 3 ||
        slash != '/' || shards < 1 || shard < 0 || shard >= shards)
      throw CLI::ValidationError("--shard", "\"" + opt->shard +
                                                "\" is not I/N with 0 <= I < N, e.g. 0/4 .. 3/4");
    const campaign::CampaignPlan plan(campaign::loadCampaign(opt->campaign));
    campaign::CampaignOptions options;
    options.outDir = opt->out;
    options.jobs = opt->jobs;
    options.shard = shard;
    options.shards = shards;
    options.progress = opt->progress || (!opt->quiet && isatty(STDERR_FILENO));
    const InterruptGuard interrupts;
    const campaign::CampaignTotals t =
        campaign::runCampaign(plan, options, [&] { return interrupts.received(); });

    if (!opt->quiet || t.errors || t.interruptedBy) {
      char rate[64] = "";
      if (t.done > 0 && t.seconds > 0)
        std::snprintf(rate, sizeof rate, " (%.0f runs/min)", 60.0 * double(t.done) / t.seconds);
      std::cout << "campaign " << plan.spec().name << ": " << t.done << " runs in "
                << campaign::formatDuration(t.seconds) << rate;
      if (t.skipped) std::cout << ", " << t.skipped << " done before";
      if (shards > 1)
        std::cout << " (shard " << shard << "/" << shards << ": " << t.runs << " of "
                  << plan.runs().size() << " runs)";
      std::cout << "; " << t.failed << " missions did not hit every target";
      if (t.errors) std::cout << ", " << t.errors << " runs failed with an error";
      std::cout << "; wrote " << opt->out << "/runs/ (uavsim report " << opt->out
                << " gathers them)\n";
    }
    if (t.interruptedBy) {
      std::cerr << "uavsim: " << InterruptGuard::name(t.interruptedBy) << ": stopped; "
                << (t.runs - t.done - t.skipped) << " runs left, which `uavsim campaign` "
                << "again runs (the finished ones are kept)\n";
      return 128 + t.interruptedBy;
    }
    return int(t.errors ? kFailed : kOk);
  };
}

}  // namespace uav::cli

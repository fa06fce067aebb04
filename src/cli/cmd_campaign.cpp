// `uavsim campaign CAMPAIGN --out DIR [--jobs N] [--shard I/N]`: every run of a campaign file,
// on N worker processes, restartably (docs/campaigns.md).
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <iostream>
#include <thread>

#include "campaign/campaign_plan.h"
#include "campaign/campaign_runner.h"
#include "campaign/progress_line.h"
#include "cli/commands.h"
#include "cli/interrupt.h"
#include "cli/option_checks.h"

namespace uav::cli {

namespace {

/// "2/4" -> shard 2 of 4; anything else is an OptionError naming --shard.
void parseShard(const std::string& text, int& shard, int& shards) {
  const std::string expected = "I/N, whole numbers with 0 <= I < N (e.g. 0/4 .. 3/4)";
  const size_t slash = text.find('/');
  if (slash == std::string::npos) refuseOption("--shard", expected, text);
  const NumberRule any = NumberRule::wholeFrom(0);
  try {
    const double i = parseNumber("--shard", text.substr(0, slash), any, INT_MAX);
    const double n = parseNumber("--shard", text.substr(slash + 1), any, INT_MAX);
    if (i < n) {
      shard = int(i);
      shards = int(n);
      return;
    }
  } catch (const OptionError&) {  // said of the whole text below
  }
  refuseOption("--shard", expected, text);
}

}  // namespace

Runner addCampaignCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "campaign", "Run every mission of a campaign file into DIR/runs/<id>/ (resumable)");
  struct Options {
    std::string campaign;
    std::string out;
    int jobs = int(std::max(1u, std::thread::hardware_concurrency()));
    int shard = 0, shards = 1;
    bool quiet = false;
    bool progress = false;
  };
  auto opt = std::make_shared<Options>();
  addPathOption(*cmd, "campaign", opt->campaign, "Campaign JSON file")->required();
  addPathOption(*cmd, "--out", opt->out,
                "Output folder (created if missing; resumed if it holds runs)", "a folder")
      ->required();
  addNumberOption(*cmd, "--jobs", opt->jobs, NumberRule::wholeFrom(1, 256),
                  "Worker processes (default: the number of cores)");
  cmd->add_option_function<std::string>(
         "--shard", [opt](const std::string& text) { parseShard(text, opt->shard, opt->shards); },
         "I/N: run only the I-th (0-based) of N disjoint slices: runs I, I+N, I+2N, ...")
      ->type_name("I/N");
  cmd->add_flag("--quiet", opt->quiet, "Print nothing on success");
  cmd->add_flag("--progress", opt->progress,
                "Progress line on stderr even when it is not a terminal");

  return [opt]() {
    const int shard = opt->shard, shards = opt->shards;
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

#include "campaign/campaign_runner.h"

#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "campaign/progress_line.h"
#include "figure/run_renderer.h"
#include "figure/team_scene.h"
#include "io/atomic_file.h"
#include "io/read_file.h"
#include "render/figure_renderer.h"
#include "render/png_writer.h"
#include "sim/summary.h"
#include "sim/world.h"
#include "team/team_report.h"
#include "team/team_world.h"

namespace uav::campaign {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int kMaxJobs = 256;

/// The counters the workers share with the parent: anonymous shared memory, so that forked
/// workers take runs from one queue and the parent can show progress.
struct SharedState {
  std::atomic<uint64_t> next{0};
  std::atomic<uint64_t> skipped{0}, done{0}, failed{0}, errors{0};
  std::atomic<int> outputFailed{0};
  std::atomic<int64_t> current[kMaxJobs];  ///< the run each worker is on, -1 idle
};
static_assert(std::atomic<uint64_t>::is_always_lock_free, "shared counters must be lock-free");

SharedState* mapSharedState() {
  void* p = ::mmap(nullptr, sizeof(SharedState), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS,
                   -1, 0);
  if (p == MAP_FAILED) throw std::runtime_error(std::string("mmap: ") + std::strerror(errno));
  auto* s = new (p) SharedState();
  for (auto& c : s->current) c = -1;
  return s;
}

std::string runDirectory(const CampaignOptions& o, const RunSpec& run) {
  return o.outDir + "/runs/" + run.id;
}

/// What a run's summary.json adds to `uavsim run`'s: which run of which campaign it is, and
/// the scenario's size, for results.csv.
json campaignBlock(const CampaignPlan& plan, const RunSpec& run, const sim::Scenario& sc) {
  json parameters = json::object();
  for (size_t k = 0; k < plan.spec().vary.size(); ++k)
    parameters[plan.spec().vary[k].key] = plan.values(run)[k];
  return json{{"name", plan.spec().name},
              {"fingerprint", plan.fingerprint()},
              {"run", run.id},
              {"index", run.index},
              {"source", plan.sourceLabel(run)},
              {"repetition", run.repetition},
              {"parameters", parameters},
              {"k", sc.planner.k},
              {"radars", sc.threats.radars.size()},
              {"sams", sc.threats.sams.size()},
              {"targets", sc.targets.size()}};
}

enum class RunResult { Succeeded, MissionFailed, Interrupted };

/// A team's run of a campaign (docs/teams.md): the team's summary (its `team` section feeds
/// the report's team columns), the team's figure and per-UAV files when kept.
RunResult runTeamOne(sim::Scenario scenario, const json& block, const KeptOutputs& keep,
                     const std::string& dir, bool drawFigure,
                     const std::function<int()>& interrupted) {
  team::TeamWorld world(std::move(scenario));
  while (!world.done()) {
    if (interrupted()) return RunResult::Interrupted;
    world.step();
  }
  const bool success = world.outcome() == team::TeamOutcome::AllTargetsHit;
  io::ensureDirectory(dir);
  if (drawFigure || (!success && keep.figuresOfFailures)) {
    figure::FigureOptions still;
    still.hud = false;
    still.widthPx = world.scenario().render.width;
    still.heightPx = world.scenario().render.height;
    still.title = world.scenario().render.title;
    render::FigureRenderer renderer(still.widthPx, still.heightPx);
    render::writePng(dir + "/figure.png", renderer.render(figure::teamScene(world, still)));
  }
  for (size_t u = 0; u < world.uavs().size(); ++u) {
    const std::string& id = world.uavs()[u].spec.id;
    if (keep.track)
      io::writeFileAtomically(dir + "/track-" + id + ".csv", team::uavTrackCsv(world, u));
    if (keep.plans)
      io::writeFileAtomically(dir + "/plans-" + id + ".json",
                              team::uavPlansJson(world, u).dump() + "\n");
  }
  json summary = team::teamSummaryJson(world);
  summary["campaign"] = block;
  io::writeFileAtomically(dir + "/summary.json", summary.dump(2) + "\n");
  return success ? RunResult::Succeeded : RunResult::MissionFailed;
}

RunResult runOne(const CampaignPlan& plan, const RunSpec& run, const CampaignOptions& options,
                 const std::function<int()>& interrupted) {
  sim::Scenario scenario = plan.scenario(run);
  const json block = campaignBlock(plan, run, scenario);
  if (scenario.isTeam) {
    const KeptOutputs& keep = plan.spec().keep;
    return runTeamOne(std::move(scenario), block, keep, runDirectory(options, run),
                      run.index < size_t(keep.figuresFirst), interrupted);
  }
  sim::World world(std::move(scenario));
  while (!world.done()) {
    if (interrupted()) return RunResult::Interrupted;
    world.step();
  }
  const bool success = world.outcome() == sim::Outcome::AllTargetsHit;
  const std::string dir = runDirectory(options, run);
  io::ensureDirectory(dir);
  const KeptOutputs& keep = plan.spec().keep;
  if (run.index < size_t(keep.figuresFirst) || (!success && keep.figuresOfFailures)) {
    // The figures are drawn from the finished world's record: no need to watch the steps.
    figure::RunRenderOptions ro;
    ro.width = world.scenario().render.width;
    ro.height = world.scenario().render.height;
    ro.figure.title = world.scenario().render.title;
    figure::RunRenderer(dir, ro, world.scenario().sim.timeLimit, world.scenario().sim.dt)
        .finish(world);
  }
  if (keep.track) io::writeFileAtomically(dir + "/track.csv", sim::trackCsv(world));
  if (keep.plans) sim::writePlansJson(world, dir + "/plans.json");
  json summary = sim::summaryJson(world);
  summary["campaign"] = block;
  // Last: its presence marks the run finished (a resumed campaign skips it).
  io::writeFileAtomically(dir + "/summary.json", summary.dump(2) + "\n");
  return success ? RunResult::Succeeded : RunResult::MissionFailed;
}

/// Takes runs from the shared queue until it is empty or the campaign is stopped.
void work(int worker, const CampaignPlan& plan, const std::vector<RunSpec>& runs,
          const CampaignOptions& options, SharedState& shared,
          const std::function<int()>& interrupted) {
  while (!interrupted() && !shared.outputFailed) {
    const uint64_t i = shared.next++;
    if (i >= runs.size()) break;
    const RunSpec& run = runs[i];
    shared.current[worker] = int64_t(run.index);
    if (!finishedSummary(plan, run, runDirectory(options, run)).is_null()) {
      ++shared.skipped;
    } else {
      try {
        switch (runOne(plan, run, options, interrupted)) {
          case RunResult::Succeeded:
            ++shared.done;
            break;
          case RunResult::MissionFailed:
            ++shared.done, ++shared.failed;
            break;
          case RunResult::Interrupted:
            break;
        }
      } catch (const io::OutputError& e) {
        std::cerr << "\nuavsim: " << e.what() << "\n";
        shared.outputFailed = 1;
      } catch (const std::exception& e) {
        std::cerr << "\nuavsim: " << plan.describe(run) << ": error: " << e.what() << "\n";
        ++shared.errors;
      }
    }
    shared.current[worker] = -1;
  }
}

/// Refuses a folder with another campaign's runs; records this campaign in DIR/campaign.json.
void prepareOutput(const CampaignPlan& plan, const CampaignOptions& options) {
  const std::string recordPath = options.outDir + "/campaign.json";
  std::error_code ec;
  if (fs::exists(recordPath, ec)) {
    const json old = json::parse(io::readFileIfPresent(recordPath).value_or(""), nullptr, false);
    const std::string fingerprint =
        old.is_object() && old.contains("fingerprint") && old["fingerprint"].is_string()
            ? old["fingerprint"].get<std::string>()
            : std::string("unreadable");
    if (fingerprint != plan.fingerprint())
      throw io::OutputError(options.outDir +
                            ": holds the runs of another campaign (or of this one "
                            "before its file or scenarios changed: fingerprint " +
                            fingerprint + ", now " + plan.fingerprint() +
                            "); use a new --out folder");
  } else if (fs::exists(options.outDir + "/runs", ec)) {
    throw io::OutputError(options.outDir +
                          ": has a runs/ folder but no campaign.json, so uavsim "
                          "did not make it; use a new --out folder");
  }
  // The record first, then runs/: shards of one campaign start side by side (Slurm's array
  // tasks), and one that looks while another prepares must find the record with the runs/
  // folder, never the folder alone (which it would refuse as not made by uavsim).
  io::ensureDirectory(options.outDir);
  io::writeFileAtomically(recordPath, plan.record().dump(2) + "\n");
  io::ensureDirectory(options.outDir + "/runs");
}

CampaignTotals totalsOf(const SharedState& s, size_t runs) {
  CampaignTotals t;
  t.runs = runs;
  t.skipped = s.skipped;
  t.done = s.done;
  t.failed = s.failed;
  t.errors = s.errors;
  return t;
}

}  // namespace

json finishedSummary(const CampaignPlan& plan, const RunSpec& run, const std::string& runDir) {
  const std::optional<std::string> text = io::readFileIfPresent(runDir + "/summary.json");
  if (!text) return nullptr;  // not run yet
  json summary = json::parse(*text, nullptr, false);
  if (!summary.is_object() || !summary.contains("campaign")) return nullptr;
  const json& c = summary["campaign"];
  if (!c.is_object() || c.value("fingerprint", "") != plan.fingerprint() ||
      c.value("run", "") != run.id)
    return nullptr;
  return summary;
}

CampaignTotals runCampaign(const CampaignPlan& plan, const CampaignOptions& options,
                           const std::function<int()>& interrupted) {
  if (options.jobs < 1 || options.jobs > kMaxJobs)
    throw std::invalid_argument("--jobs: expected 1 .. " + std::to_string(kMaxJobs));
  prepareOutput(plan, options);
  const std::vector<RunSpec> runs = plan.shard(options.shard, options.shards);
  SharedState* shared = mapSharedState();
  const auto start = std::chrono::steady_clock::now();
  ProgressLine progress(plan.spec().name, runs.size(), options.progress);
  const int jobs = int(std::min<size_t>(size_t(options.jobs), std::max<size_t>(1, runs.size())));
  int stoppedBy = 0;

  // Always worker processes, even one: this process never runs a mission or draws, so it can
  // fork again (Mesa's rendering threads do not survive fork(): a child of a process that has
  // drawn would hang in its first figure), and a crash in a run is reported, not fatal.
  {
    std::cout.flush();
    std::cerr.flush();
    std::vector<pid_t> workers;
    const pid_t parent = ::getpid();
    for (int w = 0; w < jobs; ++w) {
      const pid_t pid = ::fork();
      if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
      if (pid == 0) {
        // A campaign killed outright (SIGKILL, a scheduler's cancel) takes its workers along;
        // what they leave is whole (summary last, atomically), and a new campaign resumes.
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (::getppid() != parent) ::_exit(0);  // the parent died before prctl
        work(w, plan, runs, options, *shared, interrupted);
        std::cout.flush();
        std::cerr.flush();
        ::_exit(0);  // not exit(): the parent's static objects are the parent's to destroy
      }
      workers.push_back(pid);
    }
    size_t alive = workers.size();
    while (alive > 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      if (const int signal = interrupted(); signal && !stoppedBy) {
        stoppedBy = signal;  // a SIGTERM sent to this process alone: pass it on
        for (pid_t pid : workers)
          if (pid > 0) ::kill(pid, signal);
      }
      for (size_t w = 0; w < workers.size(); ++w) {
        if (workers[w] <= 0) continue;
        int status = 0;
        if (::waitpid(workers[w], &status, WNOHANG) != workers[w]) continue;
        workers[w] = -1;
        --alive;
        if (WIFSIGNALED(status) && !(stoppedBy && WTERMSIG(status) == stoppedBy)) {
          const int64_t run = shared->current[w];
          std::cerr << "\nuavsim: a worker died of signal " << WTERMSIG(status) << " ("
                    << strsignal(WTERMSIG(status)) << ")"
                    << (run >= 0 ? " during " + plan.describe(plan.runs()[size_t(run)]) : "")
                    << "; `uavsim campaign` again redoes it\n";
          ++shared->errors;
        }
      }
      progress.show(totalsOf(*shared, runs.size()), false);
    }
  }
  CampaignTotals totals = totalsOf(*shared, runs.size());
  totals.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  totals.interruptedBy = stoppedBy ? stoppedBy : interrupted();
  const bool outputFailed = shared->outputFailed != 0;
  progress.show(totals, true);
  shared->~SharedState();
  ::munmap(shared, sizeof(SharedState));
  if (outputFailed)
    throw io::OutputError(options.outDir + ": a run's outputs could not be written (see above)");
  return totals;
}

}  // namespace uav::campaign

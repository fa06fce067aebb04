// `uavsim report DIR`: a campaign folder's summaries into DIR/results.csv, DIR/report.md and
// DIR/report.png (drawn by scripts/campaign_report.py with Debian's matplotlib).
#include <spawn.h>
#include <sys/wait.h>

#include <iostream>

#include "campaign/campaign_report.h"
#include "cli/commands.h"
#include "cli/data_files.h"
#include "cli/option_checks.h"

extern char** environ;

namespace uav::cli {

namespace {

/// Runs python3 on the report script; returns its exit status (127: python3 not found).
int drawReportFigure(const std::string& dir) {
  const std::string script = reportScriptPath();
  const std::string csv = dir + "/results.csv", png = dir + "/report.png";
  const char* argv[] = {"python3", script.c_str(), csv.c_str(), png.c_str(), nullptr};
  pid_t pid = 0;
  if (::posix_spawnp(&pid, "python3", nullptr, nullptr, const_cast<char**>(argv), environ) != 0)
    return 127;
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid) return 1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

Runner addReportCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "report", "Gather a campaign folder into results.csv, report.md and report.png");
  struct Options {
    std::string dir;
    bool noPlot = false;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  addPathOption(*cmd, "dir", opt->dir, "The --out folder of `uavsim campaign`", "a folder")
      ->required();
  cmd->add_flag("--no-plot", opt->noPlot, "Only results.csv and report.md, no report.png");
  cmd->add_flag("--quiet", opt->quiet, "Print nothing on success");

  return [opt]() {
    const campaign::ReportTotals totals = campaign::writeReport(opt->dir);
    if (!opt->noPlot) {
      const int status = drawReportFigure(opt->dir);
      if (status != 0) {
        std::cerr << "uavsim: " << opt->dir << "/report.png: not drawn: "
                  << (status == 127 ? std::string("python3 not found")
                                    : "scripts/campaign_report.py exited with status " +
                                          std::to_string(status))
                  << " (it needs python3-matplotlib; --no-plot skips the figure)\n";
        return int(kFailed);
      }
    }
    if (!opt->quiet)
      std::cout << "report of " << totals.present << " of " << totals.runs << " runs: wrote "
                << opt->dir << "/results.csv, report.md" << (opt->noPlot ? "" : ", report.png")
                << "\n";
    if (!totals.missing.empty()) {
      std::cerr << "uavsim: " << opt->dir << ": " << totals.missing.size() << " of " << totals.runs
                << " runs have no summary yet (the first: runs/" << totals.missing.front()
                << "); `uavsim campaign` with the same file and --out finishes them\n";
      return int(kFailed);
    }
    return int(kOk);
  };
}

}  // namespace uav::cli

#pragma once
// The subcommands of the uavsim program. Each registers its options on the CLI11 app and
// returns the function that runs it; the function returns the process exit status.
#include <CLI/CLI.hpp>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace uav::cli {

/// Exit statuses, the same for every subcommand.
enum ExitStatus : int {
  kOk = 0,
  kFailed = 1,    ///< the request was valid but its answer is negative (no safe path, ...)
  kBadInput = 2,  ///< a file, field or option is wrong; the message names it
};

using Runner = std::function<int()>;

/// Prints a scenario's problems, one a line: the first kMaxProblemLines, then how many more
/// (a file of 100,000 bad threats would otherwise print 100,000 lines).
void printProblems(const std::vector<std::string>& problems, std::ostream& out);
inline constexpr size_t kMaxProblemLines = 100;

Runner addPlanCommand(CLI::App& app);
Runner addValidateCommand(CLI::App& app);
Runner addRunCommand(CLI::App& app);
Runner addRenderCommand(CLI::App& app);
Runner addSweepCommand(CLI::App& app);
Runner addViewCommand(CLI::App& app);
Runner addCompareCommand(CLI::App& app);
Runner addGenerateCommand(CLI::App& app);
Runner addCampaignCommand(CLI::App& app);
Runner addReportCommand(CLI::App& app);
Runner addExportCommand(CLI::App& app);
Runner addImportThreatsCommand(CLI::App& app);
Runner addMethodsCommand(CLI::App& app);
Runner addAllocateCommand(CLI::App& app);

}  // namespace uav::cli

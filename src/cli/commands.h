#pragma once
// The subcommands of the uavsim program. Each registers its options on the CLI11 app and
// returns the function that runs it; the function returns the process exit status.
#include <CLI/CLI.hpp>
#include <functional>

namespace uav::cli {

/// Exit statuses, the same for every subcommand.
enum ExitStatus : int {
  kOk = 0,
  kFailed = 1,    ///< the request was valid but its answer is negative (no safe path, ...)
  kBadInput = 2,  ///< a file, field or option is wrong; the message names it
};

using Runner = std::function<int()>;

Runner addPlanCommand(CLI::App& app);
Runner addValidateCommand(CLI::App& app);
Runner addRunCommand(CLI::App& app);
Runner addRenderCommand(CLI::App& app);
Runner addSweepCommand(CLI::App& app);
Runner addViewCommand(CLI::App& app);
Runner addCompareCommand(CLI::App& app);

}  // namespace uav::cli

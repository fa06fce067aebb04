// `uavsim methods`: the planning methods of the registry (method_registry.h), as a table, as
// JSON, or as the Markdown table docs/planner.md carries (a test keeps the two the same).
#include <cstdio>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "planner/method_registry.h"

namespace uav::cli {
namespace {

void printMarkdown() {
  std::printf("| method | settings | what it is |\n|---|---|---|\n");
  for (const planner::MethodEntry& row : planner::methodRegistry()) {
    const std::string settings =
        row.settingsKey.empty() ? std::string("none") : "`" + std::string(row.settingsKey) + "`";
    std::printf("| `%.*s` | %s | %.*s |\n", int(row.name.size()), row.name.data(), settings.c_str(),
                int(row.description.size()), row.description.data());
  }
}

void printJson() {
  nlohmann::json rows = nlohmann::json::array();
  for (const planner::MethodEntry& row : planner::methodRegistry())
    rows.push_back(
        {{"name", row.name}, {"description", row.description}, {"settings_key", row.settingsKey}});
  std::printf("%s\n", rows.dump(2).c_str());
}

void printTable() {
  for (const planner::MethodEntry& row : planner::methodRegistry()) {
    std::printf("%-8.*s %.*s\n", int(row.name.size()), row.name.data(), int(row.description.size()),
                row.description.data());
    if (!row.settingsKey.empty())
      std::printf("%-8s settings: %.*s\n", "", int(row.settingsKey.size()), row.settingsKey.data());
  }
}

}  // namespace

Runner addMethodsCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("methods", "List the planning methods that --method takes");
  auto json = std::make_shared<bool>(false);
  auto markdown = std::make_shared<bool>(false);
  auto* j = cmd->add_flag("--json", *json, "As a JSON array of {name, description, settings_key}");
  cmd->add_flag("--markdown", *markdown, "As the Markdown table of docs/planner.md")->excludes(j);
  return [json, markdown]() {
    if (*json)
      printJson();
    else if (*markdown)
      printMarkdown();
    else
      printTable();
    return kOk;
  };
}

}  // namespace uav::cli

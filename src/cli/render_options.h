#pragma once
// Command-line options shared by the subcommands that draw (`run`, `render`).
#include <CLI/CLI.hpp>

#include <string>

#include "figure/mission_scene.h"

namespace uav::cli {

struct DrawOptions {
  std::string size = "1024x1024";  ///< WxH
  bool noHud = false;
  bool hudTimings = false;
  std::string hide;                ///< comma-separated layer names
  std::string title;

  /// Parses size and layers; throws CLI::ValidationError naming the option on bad values.
  void resolve(int& width, int& height, figure::FigureOptions& figure) const;
};

/// Adds --size, --no-hud, --hud-timings, --hide and --title to cmd.
void addDrawOptions(CLI::App& cmd, DrawOptions& options);

}  // namespace uav::cli

#pragma once
// Command-line options shared by the subcommands that draw (`run`, `render`).
#include <CLI/CLI.hpp>
#include <string>

#include "figure/mission_scene.h"
#include "sim/scenario.h"

namespace uav::cli {

struct DrawOptions {
  std::string size;  ///< WxH; empty = the scenario's render size
  bool noHud = false;
  bool hudTimings = false;
  std::string hide;  ///< comma-separated default layers to leave out
  std::string show;  ///< comma-separated optional layers to draw (heat)
  std::string title;

  /// Parses size and layers, falling back on the scenario's render settings; throws
  /// CLI::ValidationError naming the option on bad values.
  void resolve(const sim::RenderSpec& defaults, int& width, int& height,
               figure::FigureOptions& figure) const;
};

/// Adds --size, --no-hud, --hud-timings, --hide, --show and --title to cmd.
void addDrawOptions(CLI::App& cmd, DrawOptions& options);

}  // namespace uav::cli

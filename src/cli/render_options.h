#pragma once
// Command-line options shared by the subcommands that draw (`run`, `render`).
#include <CLI/CLI.hpp>
#include <string>

#include "figure/mission_scene.h"
#include "scenario/scenario.h"

namespace uav::cli {

struct DrawOptions {
  std::string size;        ///< WxH, when given
  bool sizeGiven = false;  ///< false: the scenario's render size
  bool noHud = false;
  bool hudTimings = false;
  std::string hide;  ///< comma-separated default layers to leave out
  std::string show;  ///< comma-separated optional layers to draw (heat)
  std::string title;

  /// Parses size and layers, falling back on the scenario's render settings; throws an
  /// OptionError (--size) or a CLI::ValidationError (--hide, --show) naming the option.
  void resolve(const sim::RenderSpec& defaults, int& width, int& height,
               figure::FigureOptions& figure) const;
};

/// Adds --size, --no-hud, --hud-timings, --hide, --show and --title to cmd.
void addDrawOptions(CLI::App& cmd, DrawOptions& options);
/// Adds --size alone (checked by DrawOptions::resolve: "--size must be WxH in pixels, ...").
void addSizeOption(CLI::App& cmd, DrawOptions& options, const std::string& help);

}  // namespace uav::cli

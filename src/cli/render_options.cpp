#include "cli/render_options.h"

#include <stdexcept>

#include "cli/option_checks.h"

namespace uav::cli {

namespace {

/// "1024x768" -> 1024, 768; anything else is an OptionError naming --size.
void parseSize(const std::string& text, int& width, int& height) {
  const std::string expected =
      "WxH in pixels, each side a whole number from 16 to 8192 (e.g. 1024x768)";
  const size_t x = text.find_first_of("xX");
  if (x == std::string::npos) refuseOption("--size", expected, text);
  const NumberRule side = NumberRule::wholeFrom(16, 8192);
  try {
    width = int(parseNumber("--size", text.substr(0, x), side));
    height = int(parseNumber("--size", text.substr(x + 1), side));
  } catch (const OptionError&) {  // said of the whole text below
    refuseOption("--size", expected, text);
  }
}

}  // namespace

void addSizeOption(CLI::App& cmd, DrawOptions& o, const std::string& help) {
  cmd.add_option_function<std::string>(
         "--size",
         [&o](const std::string& text) {
           o.size = text;
           o.sizeGiven = true;
         },
         help)
      ->type_name("WxH");
}

void addDrawOptions(CLI::App& cmd, DrawOptions& o) {
  addSizeOption(cmd, o,
                "Image size WxH in pixels, 16..8192 each (default: the scenario's, 1024x1024)");
  cmd.add_flag("--no-hud", o.noHud, "Leave out the HUD panel");
  cmd.add_flag("--hud-timings", o.hudTimings,
               "Show measured planning times in the HUD (frames then differ between runs)");
  std::string layers;
  for (const auto& [layer, name] : figure::layerNames())
    layers += (layers.empty() ? "" : ",") + name;
  cmd.add_option("--hide", o.hide, "Comma-separated layers to leave out: " + layers);
  std::string optional;
  for (const auto& [layer, name] : figure::optionalLayerNames())
    optional += (optional.empty() ? "" : ",") + name;
  cmd.add_option("--show", o.show,
                 "Comma-separated optional layers to draw: " + optional +
                     " (heat: the radar cost density sum G/d^4 under the figure, log colour "
                     "scale, with a colour bar)");
  cmd.add_option("--title", o.title, "Figure title (default: scenario name and time)");
}

void DrawOptions::resolve(const sim::RenderSpec& defaults, int& width, int& height,
                          figure::FigureOptions& figure) const {
  width = defaults.width;
  height = defaults.height;
  if (sizeGiven) parseSize(size, width, height);
  try {
    figure.hidden = figure::parseLayers(hide);
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError("--hide", e.what());
  }
  try {
    figure.shown = figure::parseOptionalLayers(show);
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError("--show", e.what());
  }
  figure.hud = !noHud;
  figure.hudTimings = hudTimings;
  figure.title = title.empty() ? defaults.title : title;
  figure.widthPx = width;
  figure.heightPx = height;
}

}  // namespace uav::cli

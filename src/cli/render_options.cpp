#include "cli/render_options.h"

#include <cstdio>
#include <stdexcept>

namespace uav::cli {

void addDrawOptions(CLI::App& cmd, DrawOptions& o) {
  cmd.add_option("--size", o.size,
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
  char x = 'x';
  char rest = 0;
  width = defaults.width;
  height = defaults.height;
  const bool parsed =
      size.empty() || (std::sscanf(size.c_str(), "%d%c%d%c", &width, &x, &height, &rest) == 3 &&
                       (x == 'x' || x == 'X'));
  if (!parsed || width < 16 || height < 16 || width > 8192 || height > 8192) {
    throw CLI::ValidationError(
        "--size", "\"" + size + "\" is not WxH with each side in 16..8192, e.g. 1024x768");
  }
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

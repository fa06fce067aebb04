#pragma once
/// Layers of a mission figure: the default ones, which `--hide voronoi,circles,...` switches
/// off, and the optional ones, which `--show heat` switches on.
#include <set>
#include <string>
#include <vector>

namespace uav::figure {

enum class Layer {
  Voronoi,
  Circles,
  Planned,
  Flown,
  Targets,
  Moves,
  Uav,
  Threats,
  Labels,
  Legend,
  Title,
  Axes,
  Heat  ///< optional: the radar cost density under the figure, with its colour bar
};

/// Every default layer with its command-line name, in drawing order (`--hide`).
const std::vector<std::pair<Layer, std::string>>& layerNames();

/// Every optional layer (off unless asked for) with its command-line name (`--show`).
const std::vector<std::pair<Layer, std::string>>& optionalLayerNames();

/// Parses "voronoi,circles" into default layers. Throws std::invalid_argument naming the
/// unknown name and listing the known ones.
std::set<Layer> parseLayers(const std::string& commaSeparated);

/// Parses "heat" into optional layers, the same way.
std::set<Layer> parseOptionalLayers(const std::string& commaSeparated);

}  // namespace uav::figure

#pragma once
/// Layers of a mission figure that can be switched off (`--hide voronoi,circles,...`).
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
  Axes
};

/// Every layer with its command-line name, in drawing order.
const std::vector<std::pair<Layer, std::string>>& layerNames();

/// Parses "voronoi,circles" into layers. Throws std::invalid_argument naming the unknown name
/// and listing the known ones.
std::set<Layer> parseLayers(const std::string& commaSeparated);

}  // namespace uav::figure

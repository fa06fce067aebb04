#include "figure/layers.h"

#include <sstream>
#include <stdexcept>

namespace uav::figure {

const std::vector<std::pair<Layer, std::string>>& layerNames() {
  static const std::vector<std::pair<Layer, std::string>> names = {
      {Layer::Circles, "circles"}, {Layer::Voronoi, "voronoi"}, {Layer::Planned, "planned"},
      {Layer::Flown, "flown"},     {Layer::Moves, "moves"},     {Layer::Threats, "threats"},
      {Layer::Targets, "targets"}, {Layer::Uav, "uav"},         {Layer::Labels, "labels"},
      {Layer::Legend, "legend"},   {Layer::Title, "title"},     {Layer::Axes, "axes"},
  };
  return names;
}

std::set<Layer> parseLayers(const std::string& text) {
  std::set<Layer> out;
  std::stringstream in(text);
  for (std::string name; std::getline(in, name, ',');) {
    if (name.empty()) continue;
    bool known = false;
    for (const auto& [layer, n] : layerNames()) {
      if (n == name) {
        out.insert(layer);
        known = true;
      }
    }
    if (!known) {
      std::string list;
      for (const auto& [layer, n] : layerNames()) list += (list.empty() ? "" : ", ") + n;
      throw std::invalid_argument("unknown layer \"" + name + "\" (known: " + list + ")");
    }
  }
  return out;
}

}  // namespace uav::figure

#include "figure/layers.h"

#include <sstream>
#include <stdexcept>

namespace uav::figure {
namespace {

using Names = std::vector<std::pair<Layer, std::string>>;

std::set<Layer> parseNames(const std::string& text, const Names& names) {
  std::set<Layer> out;
  std::stringstream in(text);
  for (std::string name; std::getline(in, name, ',');) {
    if (name.empty()) continue;
    bool known = false;
    for (const auto& [layer, n] : names) {
      if (n == name) {
        out.insert(layer);
        known = true;
      }
    }
    if (!known) {
      std::string list;
      for (const auto& [layer, n] : names) list += (list.empty() ? "" : ", ") + n;
      throw std::invalid_argument("unknown layer \"" + name + "\" (known: " + list + ")");
    }
  }
  return out;
}

}  // namespace

const Names& layerNames() {
  static const Names names = {
      {Layer::Circles, "circles"}, {Layer::Voronoi, "voronoi"}, {Layer::Planned, "planned"},
      {Layer::Flown, "flown"},     {Layer::Moves, "moves"},     {Layer::Threats, "threats"},
      {Layer::Targets, "targets"}, {Layer::Uav, "uav"},         {Layer::Labels, "labels"},
      {Layer::Legend, "legend"},   {Layer::Title, "title"},     {Layer::Axes, "axes"},
  };
  return names;
}

const Names& optionalLayerNames() {
  // Off by default: the heat layer costs a grid of threat sums per figure, and the paper's
  // figures have none.
  static const Names names = {{Layer::Heat, "heat"}};
  return names;
}

std::set<Layer> parseLayers(const std::string& text) {
  return parseNames(text, layerNames());
}

std::set<Layer> parseOptionalLayers(const std::string& text) {
  return parseNames(text, optionalLayerNames());
}

}  // namespace uav::figure

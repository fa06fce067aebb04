#pragma once
/// The power diagram (Laguerre diagram, the Voronoi diagram of discs) of the kill zones, clipped
/// to the battlefield. CGAL stays behind this header (power_diagram.cpp).
///
/// Every threat is a generator: a radar with its kill disc (weight r0^2), a SAM site as a point
/// (weight 0). The power of x to generator i is |x - c_i|^2 - r_i^2, and cell i holds the points
/// whose power to i is least. Its use here is one property: if a point of cell i lies in some
/// kill disc, it lies in disc i (its power to that disc's generator is negative, and the power
/// to i is smaller still). So inside a cell only the cell's own disc can block a path, and the
/// free space crosses from cell i to a neighbour j exactly on the free stretches of their common
/// edge (the radical line, outside both discs). That makes a graph over those stretches complete.
#include <cstdint>
#include <vector>

#include "planner/geometry.h"
#include "planner/threat_field.h"

namespace uav::planner {

/// A generator of the diagram.
struct PowerGenerator {
  Vec2 position{0.0, 0.0};  ///< km
  double radius = 0.0;      ///< kill radius, km (0 for a SAM site)
  int32_t radar = -1;       ///< index into ThreatField::radars, or -1
  int32_t sam = -1;         ///< index into ThreatField::sams, or -1
  /// Power of x to this generator, km^2: negative inside the kill disc.
  double power(const Vec2& x) const { return (x - position).squaredNorm() - radius * radius; }
};

/// One cell clipped to the battlefield: a convex polygon, counter-clockwise.
struct PowerCell {
  uint32_t generator = 0;  ///< index into PowerDiagram::generators
  Polyline polygon;        ///< vertices, km; side i runs from polygon[i] to polygon[i + 1]
  /// For each side, the generator across it, or -1 where the side lies on the battlefield border.
  std::vector<int32_t> across;
};

struct PowerDiagram {
  Rect battlefield;                        ///< km; every cell lies in it
  std::vector<PowerGenerator> generators;  ///< radars first, then SAM sites (threat order)
  std::vector<PowerCell> cells;            ///< cells that meet the battlefield, by generator
  /// Cell index of each generator; -1 when it has none (hidden: its disc lies in the union of
  /// the others, or a duplicate position) or its cell misses the battlefield.
  std::vector<int32_t> cellOf;

  /// Builds the diagram of all threats, clipped to field.battlefield. With no threats at all the
  /// diagram has one free cell, the battlefield, of a generator that is no threat.
  static PowerDiagram build(const ThreatField& field);

  /// The cell holding p (least power; ties to the lower generator index), or -1 when p is
  /// outside the battlefield.
  int32_t locate(const Vec2& p) const;
};

}  // namespace uav::planner

// The corridor graph's construction: portals, nodes, arcs and their costs, and the links of a
// free point into its cell. The search over it is CorridorSearch (corridor_routes.h).
#include "planner/corridor/corridor_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

#include "planner/corridor/corridor_routes.h"
#include "planner/corridor/detour.h"
#include "planner/parallel_for.h"
#include "planner/plan.h"
#include "planner/planner.h"

namespace uav::planner {
namespace {

/// Largest turn between two vertices of a drawn arc, rad: 10 degrees, so that a wrap round a
/// kill circle of 100 km has vertices about 17 km apart.
constexpr double kArcStepRad = std::numbers::pi / 18.0;

/// The points a route's class is told by: the radars, and the SAM sites too. A SAM site is no
/// obstacle, but its cost is a hill: passing it on either side gives two local optima of J in
/// one way round the radars, and refinement cannot carry a path over the hill from one to the
/// other (on random2 at k = 1 the cheaper one passes outside two SAM sites).
std::vector<Vec2> classPoints(const ThreatField& f) {
  std::vector<Vec2> out;
  for (const Radar& r : f.radars) out.push_back(r.position);
  for (const SamSite& s : f.sams) out.push_back(s.position);
  return out;
}

}  // namespace

CorridorGraph::CorridorGraph(const ThreatField& field, double samPieceKm,
                             const RefinedParams& params)
    : field_(field),
      index_(field, 0.0),
      diagram_(PowerDiagram::build(field)),
      density_(field, samPieceKm),
      homotopy_(classPoints(field)),
      clearance_(1e-6 * std::max(field.battlefield.diagonal(), 1e-3)),
      portalPoints_(std::max<size_t>(params.portalPoints, 1)),
      threads_(params.threads) {
  addPortals();
  nodeDensity_.resize(nodes_.size());
  parallelFor(nodes_.size(), threads_, [&](size_t i) { nodeDensity_[i] = density_.at(nodes_[i]); });
  addArcs();
}

void CorridorGraph::addPortals() {
  // One side per pair of neighbouring generators: the one of the lower generator's cell.
  std::map<std::pair<uint32_t, uint32_t>, std::pair<Vec2, Vec2>> sides;
  for (const PowerCell& cell : diagram_.cells) {
    const size_t m = cell.polygon.size();
    for (size_t s = 0; s < m; ++s) {
      if (cell.across[s] < 0) continue;  // the battlefield border: nothing beyond
      const uint32_t j = static_cast<uint32_t>(cell.across[s]);
      const auto key = std::minmax(cell.generator, j);
      sides.emplace(std::pair{key.first, key.second},
                    std::pair{cell.polygon[s], cell.polygon[(s + 1) % m]});
    }
  }

  cellNodes_.assign(diagram_.cells.size(), {});
  // Nodes about half a typical cell apart along a stretch (at least one, at most portalPoints_):
  // the graph only has to tell the ways round the discs apart and start each near its best
  // line; the refined method moves the crossing points continuously.
  const Rect& rect = field_.battlefield;
  const double cellSize =
      std::sqrt(rect.width() * rect.height() /
                static_cast<double>(std::max<size_t>(diagram_.cells.size(), 1)));
  const double spacing = 0.5 * cellSize;
  const double vertexInset = rect.tolerance();
  uint32_t stretchId = 0;
  // Nodes on the free stretches of the side [a, b] (the side minus the disc of generator g),
  // each node in the cells ca and cb (cb < 0: a border side, of one cell only).
  auto addStretches = [&](const Vec2& a, const Vec2& b, const PowerGenerator& g, int32_t ca,
                          int32_t cb) {
    const Vec2 ab = b - a;
    const double len = ab.norm();
    if (len <= 0.0) return;
    // On the radical line a point is outside disc i exactly when it is outside disc j: the free
    // stretches are the side minus its chord through either generator's disc.
    std::vector<std::pair<double, double>> free;  // parameter intervals in [0, 1]
    const double insetEnd = vertexInset / len;
    const double insetDisc = 2.0 * clearance_ / len;
    bool crossesLine = false;
    if (g.radar >= 0) {
      // |a + t ab - c|^2 = r^2
      const Vec2 ac = a - g.position;
      const double A = ab.squaredNorm(), B = 2.0 * ab.dot(ac),
                   C = ac.squaredNorm() - g.radius * g.radius;
      const double disc = B * B - 4.0 * A * C;
      if (disc >= 0.0) {
        const double sq = std::sqrt(disc);
        const double t1 = (-B - sq) / (2.0 * A), t2 = (-B + sq) / (2.0 * A);
        if (t1 > 0.0) free.push_back({insetEnd, std::min(t1, 1.0) - insetDisc});
        if (t2 < 1.0) free.push_back({std::max(t2, 0.0) + insetDisc, 1.0 - insetEnd});
        crossesLine = true;
      }
    }
    if (!crossesLine) free.push_back({insetEnd, 1.0 - insetEnd});
    for (const auto& [t0, t1] : free) {
      if (t1 - t0 < 2.0 * clearance_ / len) continue;  // closed (or a hair's width)
      const Vec2 p = a + t0 * ab, q = a + t1 * ab;
      const size_t m = static_cast<size_t>(
          ceilCount((t1 - t0) * len / spacing, 1, static_cast<int>(portalPoints_)));
      for (size_t i = 0; i < m; ++i) {
        const double f = (static_cast<double>(i) + 0.5) / static_cast<double>(m);
        const uint32_t id = static_cast<uint32_t>(nodes_.size());
        nodes_.push_back(p + f * (q - p));
        nodePortal_.push_back(stretchId);
        cellNodes_[ca].push_back(id);
        if (cb >= 0) cellNodes_[cb].push_back(id);
      }
      ++stretchId;
    }
  };
  for (const auto& [pair, ends] : sides) {
    const int32_t ca = diagram_.cellOf[pair.first], cb = diagram_.cellOf[pair.second];
    if (ca < 0 || cb < 0) continue;
    addStretches(ends.first, ends.second, diagram_.generators[pair.first], ca, cb);
  }
  // The battlefield's border is no portal (nothing lies beyond), but a way may run along it:
  // where a way round the discs is best pressed against the border (k near 1 seeks the field's
  // edges), nodes only on the cells' common sides would cut inside, past the kill zones.
  for (size_t c = 0; c < diagram_.cells.size(); ++c) {
    const PowerCell& cell = diagram_.cells[c];
    for (size_t s = 0; s < cell.polygon.size(); ++s) {
      if (cell.across[s] >= 0) continue;
      addStretches(cell.polygon[s], cell.polygon[(s + 1) % cell.polygon.size()],
                   diagram_.generators[cell.generator], static_cast<int32_t>(c), -1);
    }
  }
}

std::vector<Polyline> CorridorGraph::detours(const Vec2& u, const Vec2& v, int32_t cell) const {
  const PowerGenerator& g = diagram_.generators[diagram_.cells[cell].generator];
  std::vector<Polyline> out;
  if (g.radar < 0) {  // a SAM site or the empty field: nothing to go round
    Polyline straight{u, v};
    if (safe(straight)) out.push_back(std::move(straight));
    return out;
  }
  const double rho = g.radius + clearance_;
  for (bool left : {true, false}) {
    std::optional<Polyline> path = detourPath(u, v, g.position, rho, left, kArcStepRad);
    if (!path || !safe(*path)) continue;
    // Both sides pass straight when the segment clears the disc: keep it once.
    if (!left && !out.empty() && out.front().size() == 2 && path->size() == 2) continue;
    out.push_back(std::move(*path));
  }
  return out;
}

bool CorridorGraph::safe(const Polyline& path) const {
  return flyable(field_.battlefield, index_, path);
}

CostParts CorridorGraph::arcCost(const Polyline& path, double pieceKm, const DensityValue* first,
                                 const DensityValue* last) const {
  CostParts c;
  std::vector<double> along(path.size(), 0.0);
  for (size_t i = 1; i < path.size(); ++i) along[i] = along[i - 1] + (path[i] - path[i - 1]).norm();
  const double total = along.back();
  c.fuel = total;
  if (total <= 0.0) return c;
  size_t seg = 1;
  auto pointAt = [&](double s) {
    while (seg + 1 < path.size() && along[seg] < s) ++seg;
    const double len = along[seg] - along[seg - 1];
    const double t = len > 0.0 ? std::clamp((s - along[seg - 1]) / len, 0.0, 1.0) : 0.0;
    return Vec2(path[seg - 1] + t * (path[seg] - path[seg - 1]));
  };
  const int pieces = ceilCount(total / pieceKm, 1, 1 << 30);
  const double each = total / pieces;
  DensityValue at = first != nullptr ? *first : density_.at(path.front());
  for (int j = 0; j < pieces; ++j) {
    const DensityValue mid = density_.at(pointAt((j + 0.5) * each));
    const bool end = j + 1 == pieces;
    const DensityValue next = end ? (last != nullptr ? *last : density_.at(path.back()))
                                  : density_.at(pointAt((j + 1) * each));
    const double w = each / 6.0;
    c.radar += w * (at.radar + 4.0 * mid.radar + next.radar);
    c.sam += w * (at.sam + 4.0 * mid.sam + next.sam);
    at = next;
  }
  return c;
}

double CorridorGraph::pieceFor(int32_t cell, const Polyline& path) const {
  // Simpson's rule on pieces of the distance to the cell's generator (its nearest threat by
  // power): the graph only ranks ways; the refined method integrates precisely.
  const Vec2 c = diagram_.generators[diagram_.cells[cell].generator].position;
  double d = std::numeric_limits<double>::infinity();
  for (size_t i = 1; i < path.size(); ++i)
    d = std::min(d, distancePointSegment(path[i - 1], path[i], c));
  const double diag = field_.battlefield.diagonal();
  return std::clamp(d, 1e-3 * diag, diag / 8.0);
}

void CorridorGraph::addArcs() {
  // Each cell's arcs are found and costed on their own (on every core), then laid end to end
  // in cell order: the same arcs, ids and costs as one loop over the cells would give.
  struct CellArcs {
    std::vector<Arc> arcs;  ///< `first` counts from the cell's own points
    std::vector<Vec2> points;
  };
  std::vector<CellArcs> perCell(diagram_.cells.size());
  parallelFor(perCell.size(), threads_, [&](size_t c) {
    const std::vector<uint32_t>& ns = cellNodes_[c];
    CellArcs& out = perCell[c];
    for (size_t i = 0; i < ns.size(); ++i) {
      for (size_t j = i + 1; j < ns.size(); ++j) {
        const uint32_t u = ns[i], v = ns[j];
        if (nodePortal_[u] == nodePortal_[v]) continue;
        for (Polyline& path : detours(nodes_[u], nodes_[v], static_cast<int32_t>(c))) {
          Arc arc{u, v, static_cast<uint32_t>(out.points.size()),
                  static_cast<uint32_t>(path.size()),
                  arcCost(path, pieceFor(static_cast<int32_t>(c), path), &nodeDensity_[u],
                          &nodeDensity_[v])};
          out.points.insert(out.points.end(), path.begin(), path.end());
          out.arcs.push_back(arc);
        }
      }
    }
  });
  for (CellArcs& cell : perCell) {
    const uint32_t base = static_cast<uint32_t>(points_.size());
    for (Arc& arc : cell.arcs) {
      arc.first += base;
      arcs_.push_back(arc);
    }
    points_.insert(points_.end(), cell.points.begin(), cell.points.end());
    cell = CellArcs{};
  }
  // Adjacency in compressed form, each node's arcs by (other end, arc id): a fixed search order.
  std::vector<std::vector<std::pair<uint32_t, uint32_t>>> adj(nodes_.size());
  for (uint32_t i = 0; i < arcs_.size(); ++i) {
    adj[arcs_[i].a].push_back({arcs_[i].b, i});
    adj[arcs_[i].b].push_back({arcs_[i].a, i});
  }
  offsets_.assign(nodes_.size() + 1, 0);
  for (size_t v = 0; v < nodes_.size(); ++v) {
    std::sort(adj[v].begin(), adj[v].end());
    offsets_[v + 1] = offsets_[v] + static_cast<uint32_t>(adj[v].size());
    for (const auto& [other, arc] : adj[v]) adjacency_.push_back(arc);
  }
}

Polyline CorridorGraph::arcPath(size_t i) const {
  const Arc& a = arcs_[i];
  return Polyline(points_.begin() + a.first, points_.begin() + a.first + a.count);
}

std::vector<CorridorRoute> CorridorGraph::routes(const Vec2& start, const Vec2& goal, double k,
                                                 size_t count, double slack) const {
  return CorridorSearch(*this).routes(start, goal, k, count, slack);
}

CorridorBlock CorridorGraph::blocked(const Vec2& start, const Vec2& goal) const {
  return CorridorSearch(*this).blocked(start, goal);
}

Polyline CorridorGraph::leaveCircle(const Vec2& p) const {
  return leaveKillCircle(field_, p, clearance_);
}

std::vector<CorridorGraph::Link> CorridorGraph::links(const Vec2& p, int32_t cell,
                                                      const Vec2* other) const {
  std::vector<Link> out;
  if (cell < 0) return out;
  for (uint32_t node : cellNodes_[cell]) {
    for (Polyline& path : detours(p, nodes_[node], cell)) {
      const CostParts cost = arcCost(path, pieceFor(cell, path), nullptr, &nodeDensity_[node]);
      out.push_back({node, std::move(path), cost});
    }
  }
  if (other != nullptr) {
    for (Polyline& path : detours(p, *other, cell)) {
      const CostParts cost = arcCost(path, pieceFor(cell, path), nullptr, nullptr);
      out.push_back({std::numeric_limits<uint32_t>::max(), std::move(path), cost});  // to `other`
    }
  }
  return out;
}

}  // namespace uav::planner

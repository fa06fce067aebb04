// The corridor graph's search: links from the start and the goal into their cells, a Dijkstra
// from each end, and alternative routes through other nodes ("via" routes) kept when they go
// round the kill discs another way.
#include "planner/corridor/corridor_routes.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <sstream>

#include "planner/plan.h"

namespace uav::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();

void append(Polyline& line, const Polyline& more) {
  for (const Vec2& p : more)
    if (line.empty() || line.back() != p) line.push_back(p);
}

}  // namespace

CorridorSearch::CorridorSearch(const CorridorGraph& graph)
    : g_(graph),
      field_(graph.field_),
      diagram_(graph.diagram_),
      density_(graph.density_),
      homotopy_(graph.homotopy_),
      clearance_(graph.clearance_),
      nodes_(graph.nodes_),
      cellNodes_(graph.cellNodes_),
      arcs_(graph.arcs_),
      offsets_(graph.offsets_),
      adjacency_(graph.adjacency_) {}

/// One Dijkstra from a set of links into the graph, stopped once labels pass `limit`.
struct CorridorSearch::Dijkstra {
  std::vector<double> label;
  std::vector<uint32_t> viaArc;   ///< arc that reached the node, or kNone for a link
  std::vector<uint32_t> viaLink;  ///< link that reached the node (when viaArc is kNone)
  std::vector<char> settled;

  Dijkstra(const CorridorGraph& g, const std::vector<Link>& links, double k,
           const std::function<double(uint32_t, double)>& onSettle) {
    const size_t n = g.nodes_.size();
    label.assign(n, kInf);
    viaArc.assign(n, kNone);
    viaLink.assign(n, kNone);
    settled.assign(n, 0);
    using Entry = std::pair<double, uint32_t>;  // ties go to the smaller node id
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
    for (uint32_t i = 0; i < links.size(); ++i) {
      const Link& l = links[i];
      if (l.node == kNone) continue;
      const double w = l.cost.weighted(k);
      if (w < label[l.node]) {
        label[l.node] = w;
        viaLink[l.node] = i;
        heap.push({w, l.node});
      }
    }
    double limit = kInf;
    while (!heap.empty()) {
      const auto [d, v] = heap.top();
      heap.pop();
      if (settled[v] || d > label[v]) continue;
      if (d > limit) break;
      settled[v] = 1;
      limit = std::min(limit, onSettle(v, d));
      for (uint32_t e = g.offsets_[v]; e < g.offsets_[v + 1]; ++e) {
        const Arc& arc = g.arcs_[g.adjacency_[e]];
        const uint32_t to = arc.a == v ? arc.b : arc.a;
        const double nd = d + arc.cost.weighted(k);
        if (!settled[to] && nd < label[to]) {
          label[to] = nd;
          viaArc[to] = g.adjacency_[e];
          viaLink[to] = kNone;
          heap.push({nd, to});
        }
      }
    }
  }

  /// The path from the search's own end to node v (links[viaLink] first), and its cost; the
  /// nodes passed are appended to `nodes` when given.
  std::pair<Polyline, CostParts> pathTo(const CorridorGraph& g, const std::vector<Link>& links,
                                        uint32_t v, std::vector<uint32_t>* nodes = nullptr) const {
    std::vector<std::pair<uint32_t, bool>> arcs;  // (arc, traversed a -> b), from v backwards
    uint32_t at = v;
    if (nodes) nodes->push_back(at);
    while (viaArc[at] != kNone) {
      const Arc& arc = g.arcs_[viaArc[at]];
      const uint32_t from = arc.a == at ? arc.b : arc.a;
      arcs.push_back({viaArc[at], arc.a == from});
      at = from;
      if (nodes) nodes->push_back(at);
    }
    const Link& link = links[viaLink[at]];
    Polyline path = link.path;
    CostParts cost = link.cost;
    for (auto it = arcs.rbegin(); it != arcs.rend(); ++it) {
      Polyline piece = g.arcPath(it->first);
      if (!it->second) std::reverse(piece.begin(), piece.end());
      append(path, piece);
      cost += g.arcs_[it->first].cost;
    }
    return {path, cost};
  }
};

std::vector<CorridorRoute> CorridorSearch::routes(const Vec2& start, const Vec2& goal, double k,
                                                  size_t count, double slack) const {
  std::vector<CorridorRoute> out;
  const Rect& rect = field_.battlefield;
  if (!rect.contains(start) || !rect.contains(goal) || count == 0) return out;
  const double tol = rect.tolerance();
  if (field_.radarMargin(start) < -tol || field_.radarMargin(goal) < -tol) return out;

  // A point on a kill circle first leaves it along the radius; the graph joins from there.
  Polyline startExit = leaveCircle(start), goalExit = leaveCircle(goal);
  const bool startTouches = field_.radarMargin(start) <= 0.0;
  const bool goalTouches = field_.radarMargin(goal) <= 0.0;
  if ((startTouches && startExit.empty()) || (goalTouches && goalExit.empty())) return out;
  const Vec2 s = startExit.empty() ? start : startExit.back();
  const Vec2 g = goalExit.empty() ? goal : goalExit.back();
  CostParts prefix, suffix;
  if (!startExit.empty()) prefix = density_.polyline(startExit, clearance_ * 1e3);
  if (!goalExit.empty()) suffix = density_.polyline(goalExit, clearance_ * 1e3);
  std::reverse(goalExit.begin(), goalExit.end());  // from the exit point to the goal

  const int32_t cs = diagram_.locate(s), cg = diagram_.locate(g);
  std::vector<Link> fromStart = links(s, cs, cs == cg ? &g : nullptr);
  std::vector<Link> fromGoal = links(g, cg, nullptr);

  // The best exit link at each node the goal can be reached from.
  std::vector<std::pair<uint32_t, uint32_t>> goalLinkOf;  // (node, link), sorted by node
  for (uint32_t i = 0; i < fromGoal.size(); ++i) goalLinkOf.push_back({fromGoal[i].node, i});
  std::sort(goalLinkOf.begin(), goalLinkOf.end());
  auto bestGoalLink = [&](uint32_t node) -> std::pair<double, uint32_t> {
    auto it = std::lower_bound(goalLinkOf.begin(), goalLinkOf.end(), std::pair{node, 0u});
    double w = kInf;
    uint32_t link = kNone;
    for (; it != goalLinkOf.end() && it->first == node; ++it) {
      const double lw = fromGoal[it->second].cost.weighted(k);
      if (lw < w) {
        w = lw;
        link = it->second;
      }
    }
    return {w, link};
  };

  // The cheapest route: a direct link in a shared cell, or start search + goal link.
  double best = kInf;
  uint32_t bestDirect = kNone, bestNode = kNone;
  for (uint32_t i = 0; i < fromStart.size(); ++i) {
    if (fromStart[i].node != kNone) continue;
    const double w = fromStart[i].cost.weighted(k);
    if (w < best) {
      best = w;
      bestDirect = i;
    }
  }
  const double factor = count > 1 ? 1.0 + slack : 1.0;
  const Dijkstra fwd(g_, fromStart, k, [&](uint32_t v, double d) {
    const auto [w, link] = bestGoalLink(v);
    if (link != kNone && d + w < best) {
      best = d + w;
      bestNode = v;
      bestDirect = kNone;
    }
    return best * factor;
  });
  if (!std::isfinite(best)) return out;

  auto finish = [&](Polyline path, CostParts cost) {
    Polyline full = startExit;
    append(full, path);
    append(full, goalExit);
    cost += prefix;
    cost += suffix;
    out.push_back({std::move(full), cost, cost.weighted(k)});
  };
  std::vector<char> onRoute(nodes_.size(), 0);  // nodes of the routes kept so far
  std::vector<uint32_t> routeNodes;
  if (bestDirect != kNone) {
    finish(fromStart[bestDirect].path, fromStart[bestDirect].cost);
  } else {
    auto [path, cost] = fwd.pathTo(g_, fromStart, bestNode, &routeNodes);
    const Link& exit = fromGoal[bestGoalLink(bestNode).second];
    Polyline tail = exit.path;
    std::reverse(tail.begin(), tail.end());
    append(path, tail);
    cost += exit.cost;
    finish(std::move(path), cost);
  }
  if (count == 1) return out;

  // Alternatives: through node v, the start tree's path to v and the goal tree's path back.
  const double limit = best * (1.0 + slack);
  const Dijkstra bwd(g_, fromGoal, k, [&](uint32_t, double) { return limit; });
  struct Via {
    double total;
    uint32_t node;  ///< kNone: a direct link
    uint32_t link;
  };
  std::vector<Via> vias;
  for (uint32_t i = 0; i < fromStart.size(); ++i)
    if (fromStart[i].node == kNone && i != bestDirect)
      vias.push_back({fromStart[i].cost.weighted(k), kNone, i});
  for (uint32_t v = 0; v < nodes_.size(); ++v) {
    if (!fwd.settled[v] || !bwd.settled[v]) continue;
    const double total = fwd.label[v] + bwd.label[v];
    if (total <= limit) vias.push_back({total, v, kNone});
  }
  std::sort(vias.begin(), vias.end(), [](const Via& a, const Via& b) {
    return std::tie(a.total, a.node, a.link) < std::tie(b.total, b.node, b.link);
  });
  for (uint32_t v : routeNodes) onRoute[v] = 1;
  // A via node on a kept route gives back (nearly) that route: subpaths of shortest paths are
  // shortest. Only the others are built and checked, at most 32 per route wanted.
  const size_t maxChecks = 32 * count;
  size_t checks = 0;
  for (const Via& via : vias) {
    if (out.size() >= count || checks >= maxChecks) break;
    if (via.node != kNone && onRoute[via.node]) continue;
    ++checks;
    Polyline path;
    CostParts cost;
    routeNodes.clear();
    if (via.node == kNone) {
      path = fromStart[via.link].path;
      cost = fromStart[via.link].cost;
    } else {
      auto [head, headCost] = fwd.pathTo(g_, fromStart, via.node, &routeNodes);
      auto [back, backCost] = bwd.pathTo(g_, fromGoal, via.node, &routeNodes);
      std::reverse(back.begin(), back.end());
      path = std::move(head);
      append(path, back);
      cost = headCost;
      cost += backCost;
    }
    Polyline full = startExit;
    append(full, path);
    append(full, goalExit);
    bool fresh = true;
    for (const CorridorRoute& r : out) fresh = fresh && !homotopy_.sameClass(full, r.path);
    if (!fresh) continue;
    for (uint32_t v : routeNodes) onRoute[v] = 1;
    finish(std::move(path), cost);
  }
  return out;
}

CorridorBlock CorridorSearch::blocked(const Vec2& start, const Vec2& goal) const {
  CorridorBlock b;
  const Rect& rect = field_.battlefield;
  auto inside = [&](const Vec2& p) -> std::string {
    for (const Radar& r : field_.radars)
      if ((p - r.position).norm() < r.killRadius) return r.id;
    return "";
  };
  if (!rect.contains(start)) return {"the start lies outside the battlefield", {}};
  if (!rect.contains(goal)) return {"the goal lies outside the battlefield", {}};
  if (const std::string id = inside(start); !id.empty())
    return {"the start lies inside the kill zone of " + id, {id}};
  if (const std::string id = inside(goal); !id.empty())
    return {"the goal lies inside the kill zone of " + id, {id}};

  // Flood the free region of each end through the graph; the smaller one is the enclosed one.
  auto region = [&](const Vec2& p, std::vector<int32_t>& cells) {
    Polyline exit = leaveCircle(p);
    const Vec2 q = exit.empty() ? p : exit.back();
    const int32_t c = diagram_.locate(q);
    std::vector<char> seen(nodes_.size(), 0);
    std::vector<uint32_t> stack;
    if (c >= 0) {
      cells.push_back(c);
      for (const Link& l : links(q, c, nullptr))
        if (!seen[l.node]) {
          seen[l.node] = 1;
          stack.push_back(l.node);
        }
    }
    size_t size = 0;
    while (!stack.empty()) {
      const uint32_t v = stack.back();
      stack.pop_back();
      ++size;
      for (uint32_t e = offsets_[v]; e < offsets_[v + 1]; ++e) {
        const Arc& arc = arcs_[adjacency_[e]];
        const uint32_t to = arc.a == v ? arc.b : arc.a;
        if (!seen[to]) {
          seen[to] = 1;
          stack.push_back(to);
        }
      }
    }
    for (size_t cell = 0; cell < cellNodes_.size(); ++cell)
      for (uint32_t n : cellNodes_[cell])
        if (seen[n]) {
          cells.push_back(static_cast<int32_t>(cell));
          break;
        }
    return size;
  };
  std::vector<int32_t> startCells, goalCells;
  const size_t startSize = region(start, startCells);
  const size_t goalSize = region(goal, goalCells);
  const bool goalEnclosed = goalSize <= startSize;
  std::vector<int32_t>& cells = goalEnclosed ? goalCells : startCells;
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  std::vector<uint32_t> radars;
  bool border = false;
  for (int32_t c : cells) {
    const PowerCell& cell = diagram_.cells[c];
    const PowerGenerator& g = diagram_.generators[cell.generator];
    if (g.radar >= 0) radars.push_back(static_cast<uint32_t>(g.radar));
    for (int32_t a : cell.across) border = border || a < 0;
  }
  std::sort(radars.begin(), radars.end());
  std::ostringstream o;
  o << (goalEnclosed ? "the goal" : "the start") << " is enclosed by the kill zones of ";
  const size_t shown = std::min<size_t>(radars.size(), 8);
  for (size_t i = 0; i < shown; ++i) {
    o << (i ? ", " : "") << field_.radars[radars[i]].id;
    b.enclosingThreats.push_back(field_.radars[radars[i]].id);
  }
  if (radars.size() > shown) o << " and " << radars.size() - shown << " more";
  if (radars.empty()) o << "no radar";
  if (border) o << " and the battlefield border";
  b.reason = o.str();
  return b;
}

}  // namespace uav::planner

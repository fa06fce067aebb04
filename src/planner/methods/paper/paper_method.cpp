#include "planner/methods/paper/paper_method.h"

#include <algorithm>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <tuple>

#include "planner/corridor/corridor_graph.h"
#include "planner/parallel_for.h"
#include "planner/planner.h"
#include "planner/roadmap/roadmap_border.h"

namespace uav::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Cost of the piece [from, to] of a roadmap edge. Fuel and radar are evaluated on the piece;
/// the SAM term of equation (2) is a per-edge quantity that does not scale with length, so a
/// piece carries the edge's SAM term in proportion to its length (two pieces sum to the edge,
/// and a zero-length piece is free).
CostParts edgePieceCost(const CostModel& model, const Vec2& from, const Vec2& to,
                        const CostParts& edge) {
  CostParts c = model.segment(from, to);
  c.sam = edge.fuel > 0.0 ? edge.sam * (c.fuel / edge.fuel) : 0.0;
  return c;
}

/// An APF connector that joins a point to roadmap edge `edge` at `join`.
struct Connector {
  uint32_t edge;
  Vec2 join;
  ApfResult apf;
  CostParts cost;  ///< of the APF leg alone
  CostParts toA;   ///< of the edge piece from join to the edge's node a
  CostParts toB;   ///< of the edge piece from join to node b
};

/// The roadmap's edge costs and its search as the pipeline reads them: a planner's own (costed
/// as the search reaches them, where the planner costs so), or the fallback's lists.
class RoadmapCosts {
 public:
  explicit RoadmapCosts(const Planner& planner) : planner_(&planner) {}
  RoadmapCosts(const std::vector<CostParts>& costs, const Graph& graph)
      : costs_(&costs), graph_(&graph) {}

  CostParts cost(uint32_t edge) const {
    return planner_ != nullptr ? planner_->edgeCost(edge) : (*costs_)[edge];
  }
  bool lethal(uint32_t edge) const {
    return planner_ != nullptr ? planner_->edgeLethal(edge) : (*costs_)[edge].lethal;
  }
  std::vector<ShortestPath> search(const std::vector<Source>& sources,
                                   const std::vector<uint32_t>& targets,
                                   const std::vector<double>& targetExtra) const {
    return planner_ != nullptr ? planner_->searchRoadmap(sources, targets, targetExtra)
                               : dijkstra(*graph_, sources, targets, targetExtra);
  }

 private:
  const Planner* planner_ = nullptr;
  const std::vector<CostParts>* costs_ = nullptr;
  const Graph* graph_ = nullptr;
};

/// What the pipeline runs on: the planner's own roadmap, or (for the fallback) the roadmap
/// completed by the battlefield's border, with APF settings scaled to the field.
struct PipelineInputs {
  const VoronoiRoadmap& map;
  RoadmapCosts costs;
  size_t safeEdgeCount;
  const ApfParams& apf;
  const ThreatIndex& index;  ///< reach at least apf.rho0
  /// A connector whose APF leg does not arrive joins its edge by a straight segment when that is
  /// clear of every kill zone (the fallback's "another way of joining").
  bool straightJoins = false;
};

/// The paper's pipeline over one planner's shared parts.
class PaperPipeline {
 public:
  PaperPipeline(const Planner& p, const PipelineInputs& in)
      : p_(p), in_(in), field_(p.field()), map_(in.map) {}

  Plan plan(const Vec2& start, const Vec2& goal, double initialHeading) const;

 private:
  std::vector<uint32_t> nearestEdges(const Vec2& p) const;
  /// The connector joining `point` to `edge`, when its leg arrives and is safe.
  std::optional<Connector> connector(const Vec2& point, bool fromPoint, double heading,
                                     uint32_t edge) const;
  /// The entry connectors from the start and the exit connectors to the goal (none when no
  /// entry arrives), in the order of their edges' distance.
  std::pair<std::vector<Connector>, std::vector<Connector>> connectors(const Vec2& start,
                                                                       const Vec2& goal,
                                                                       double heading) const;

  const Planner& p_;
  const PipelineInputs& in_;
  const ThreatField& field_;
  const VoronoiRoadmap& map_;
};

std::vector<uint32_t> PaperPipeline::nearestEdges(const Vec2& p) const {
  std::vector<std::pair<double, uint32_t>> byDistance;
  for (uint32_t i = 0; i < map_.edges.size(); ++i) {
    if (in_.costs.lethal(i)) continue;
    const RoadmapEdge& e = map_.edges[i];
    byDistance.emplace_back(distancePointSegment(map_.edgeStart(e), map_.edgeEnd(e), p), i);
  }
  const size_t keep = std::min(byDistance.size(), p_.params().connectorCandidates);
  std::partial_sort(byDistance.begin(), byDistance.begin() + keep, byDistance.end());
  std::vector<uint32_t> ids;
  for (size_t i = 0; i < keep; ++i) ids.push_back(byDistance[i].second);
  return ids;
}

std::optional<Connector> PaperPipeline::connector(const Vec2& point, bool fromPoint, double heading,
                                                  uint32_t edge) const {
  // fromPoint: APF from the start to the edge; otherwise from the edge to the goal itself (the
  // improved APF lets that goal sit close to a threat).
  const ApfParams& apfParams = in_.apf;
  const RoadmapEdge& e = map_.edges[edge];
  const Vec2 a = map_.edgeStart(e), b = map_.edgeEnd(e);
  const Vec2 join = closestPointOnSegment(a, b, point);
  ApfResult apf = fromPoint ? runApf(in_.index, apfParams, point, join, heading)
                            : runApf(in_.index, apfParams, join, point, NAN);
  if (apf.status != ApfStatus::Reached && in_.straightJoins && !in_.index.lethal(point, join)) {
    apf.status = ApfStatus::Reached;
    apf.path = fromPoint ? Polyline{point, join} : Polyline{join, point};
  }
  if (apf.status != ApfStatus::Reached) return std::nullopt;
  CostParts cost = polylineCost(p_.costModel(), in_.index, apf.path, p_.costPieceLength());
  if (cost.lethal) return std::nullopt;
  const CostParts whole = in_.costs.cost(edge);
  return Connector{edge,
                   join,
                   std::move(apf),
                   cost,
                   edgePieceCost(p_.costModel(), join, a, whole),
                   edgePieceCost(p_.costModel(), join, b, whole)};
}

std::pair<std::vector<Connector>, std::vector<Connector>> PaperPipeline::connectors(
    const Vec2& start, const Vec2& goal, double heading) const {
  // The walks are independent, hundreds of steps each, and most of a plan: all of them at once
  // on every core, the goal's too (they are not needed when no entry arrives, which is rare),
  // each into its own slot, so the connectors are the same for any thread count.
  const std::vector<uint32_t> fromStart = nearestEdges(start), toGoal = nearestEdges(goal);
  std::vector<std::optional<Connector>> slots(fromStart.size() + toGoal.size());
  parallelFor(slots.size(), p_.params().connectorThreads, [&](size_t i) {
    slots[i] = i < fromStart.size() ? connector(start, true, heading, fromStart[i])
                                    : connector(goal, false, NAN, toGoal[i - fromStart.size()]);
  });
  std::pair<std::vector<Connector>, std::vector<Connector>> out;
  for (size_t i = 0; i < slots.size(); ++i)
    if (slots[i]) (i < fromStart.size() ? out.first : out.second).push_back(std::move(*slots[i]));
  if (out.first.empty()) out.second.clear();
  return out;
}

Plan PaperPipeline::plan(const Vec2& start, const Vec2& goal, double initialHeading) const {
  Plan plan;
  plan.k = p_.params().k;
  if (field_.inKillZone(start)) {
    plan.status = PlanStatus::StartInKillZone;
    plan.reason = "the start lies inside a radar's kill zone";
    return plan;
  }
  if (field_.inKillZone(goal)) {
    plan.status = PlanStatus::GoalInKillZone;
    plan.reason = "the goal lies inside a radar's kill zone";
    return plan;
  }

  const double k = plan.k;
  double bestTotal = kInf;

  // Through the roadmap: one multi-source Dijkstra. Each entry connector seeds both ends of
  // its edge with (connector + edge piece) cost; each exit connector adds (edge piece +
  // connector) at both ends of its edge.
  const auto [entries, exits] = connectors(start, goal, initialHeading);
  if (!exits.empty()) {
    std::vector<Source> sources;
    std::map<uint32_t, std::pair<double, size_t>>
        entryAt;  // node -> (label, entry index), first wins ties
    for (size_t i = 0; i < entries.size(); ++i) {
      const Connector& c = entries[i];
      const RoadmapEdge& e = map_.edges[c.edge];
      for (const auto& [node, piece] : {std::pair{e.a, c.toA}, std::pair{e.b, c.toB}}) {
        const double label = c.cost.weighted(k) + piece.weighted(k);
        sources.push_back({node, label});
        auto it = entryAt.find(node);
        if (it == entryAt.end() || label < it->second.first) entryAt[node] = {label, i};
      }
    }
    std::vector<uint32_t> targets;
    for (const Connector& c : exits) {
      targets.push_back(map_.edges[c.edge].a);
      targets.push_back(map_.edges[c.edge].b);
    }
    std::sort(targets.begin(), targets.end());
    targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
    // Beyond each target node, the least of its exits' (edge piece + connector): the search
    // stops once no target left can beat the best total found (the choice below is the same,
    // and a search need not exhaust a part of the roadmap cut off from a far exit).
    std::vector<double> extra(targets.size(), kInf);
    for (const Connector& x : exits) {
      const RoadmapEdge& e = map_.edges[x.edge];
      for (const auto& [node, piece] : {std::pair{e.a, x.toA}, std::pair{e.b, x.toB}}) {
        double& at =
            extra[std::lower_bound(targets.begin(), targets.end(), node) - targets.begin()];
        at = std::min(at, piece.weighted(k) + x.cost.weighted(k));
      }
    }
    const std::vector<ShortestPath> routes = in_.costs.search(sources, targets, extra);
    auto routeTo = [&](uint32_t node) -> const ShortestPath& {
      return routes[std::lower_bound(targets.begin(), targets.end(), node) - targets.begin()];
    };

    // The best (entry, route, exit) combination; strict < keeps the first (nearest) on ties.
    struct Choice {
      size_t entry = SIZE_MAX, exit = SIZE_MAX;
      const ShortestPath* route = nullptr;  // null: entry and exit share an edge, no graph search
      bool exitViaA = false;
    } best;
    for (size_t j = 0; j < exits.size(); ++j) {
      const Connector& x = exits[j];
      const RoadmapEdge& e = map_.edges[x.edge];
      for (const auto& [node, piece, viaA] :
           {std::tuple{e.a, x.toA, true}, std::tuple{e.b, x.toB, false}}) {
        const ShortestPath& r = routeTo(node);
        if (r.status != SearchStatus::Found) continue;
        const double total = r.cost + piece.weighted(k) + x.cost.weighted(k);
        if (total < bestTotal) {
          bestTotal = total;
          best = {entryAt.at(r.nodes.front()).second, j, &r, viaA};
        }
      }
      for (size_t i = 0; i < entries.size(); ++i) {  // along one shared edge, join to join
        if (entries[i].edge != x.edge) continue;
        const CostParts piece =
            edgePieceCost(p_.costModel(), entries[i].join, x.join, in_.costs.cost(x.edge));
        const double total = entries[i].cost.weighted(k) + piece.weighted(k) + x.cost.weighted(k);
        if (total < bestTotal) {
          bestTotal = total;
          best = {i, j, nullptr, false};
        }
      }
    }

    if (best.exit != SIZE_MAX) {
      const Connector& in = entries[best.entry];
      const Connector& out = exits[best.exit];
      PlanPart routePart{PlanPart::Kind::Route, {in.join}, {}, std::nullopt};
      if (best.route == nullptr) {
        routePart.points.push_back(out.join);
        routePart.cost = edgePieceCost(p_.costModel(), in.join, out.join, in_.costs.cost(out.edge));
      } else {
        const ShortestPath& r = *best.route;
        const RoadmapEdge& inEdge = map_.edges[in.edge];
        routePart.cost = r.nodes.front() == inEdge.a ? in.toA : in.toB;
        for (size_t i = 0; i < r.nodes.size(); ++i) {
          routePart.points.push_back(map_.nodes[r.nodes[i]]);
          if (i > 0) routePart.cost += in_.costs.cost(r.edges[i - 1]);
        }
        routePart.cost += best.exitViaA ? out.toA : out.toB;
        routePart.points.push_back(out.join);
        plan.routeNodes = r.nodes;
        plan.routeEdges = r.edges;
      }
      plan.parts = {PlanPart{PlanPart::Kind::StartConnector, in.apf.path, in.cost, std::nullopt},
                    std::move(routePart),
                    PlanPart{PlanPart::Kind::GoalConnector, out.apf.path, out.cost, std::nullopt}};
    }
  }

  // One APF leg from start to goal: when allowed, or when there is no usable roadmap at all.
  if (p_.params().allowDirect || in_.safeEdgeCount == 0) {
    ApfResult apf = runApf(in_.index, in_.apf, start, goal, initialHeading);
    if (apf.status != ApfStatus::Reached && in_.straightJoins && !in_.index.lethal(start, goal)) {
      apf.status = ApfStatus::Reached;
      apf.path = {start, goal};
    }
    if (apf.status == ApfStatus::Reached) {
      const CostParts cost =
          polylineCost(p_.costModel(), in_.index, apf.path, p_.costPieceLength());
      if (!cost.lethal && cost.weighted(k) < bestTotal) {
        bestTotal = cost.weighted(k);
        plan.parts = {PlanPart{PlanPart::Kind::Direct, std::move(apf.path), cost, std::nullopt}};
        plan.routeNodes.clear();
        plan.routeEdges.clear();
      }
    }
  }

  if (plan.parts.empty()) {
    plan.status = PlanStatus::NoSafePath;
    plan.reason = in_.safeEdgeCount == 0 ? "no safe direct connector from the start to the goal"
                  : entries.empty()      ? "no connector from the start reaches the roadmap safely"
                  : exits.empty()        ? "no connector from the roadmap reaches the goal safely"
                                         : "the roadmap has no safe route between the connectors";
    return plan;
  }
  finishPlan(field_, plan, &p_.threatIndex());
  return plan;
}

}  // namespace

Plan planPaperPipeline(const Planner& planner, const Vec2& start, const Vec2& goal,
                       double heading) {
  const PipelineInputs in{planner.roadmap(), RoadmapCosts(planner), planner.safeEdgeCount(),
                          planner.params().apf, planner.threatIndex()};
  return PaperPipeline(planner, in).plan(start, goal, heading);
}

namespace {

/// The APF's lengths scaled with the field (the paper's 1 km step, 150 km influence and 1.5 km
/// arrival are for its 4000 km field), its turn per step kept at the UAV's turn per km.
ApfParams scaledApf(const ApfParams& apf, const Rect& field) {
  const double scale = std::max(field.width(), field.height()) / 4000.0;
  ApfParams out = apf;
  const double turnPerKm = apf.maxTurn / apf.step;
  out.step = apf.step * scale;
  out.rho0 = apf.rho0 * scale;
  out.goalTolerance = apf.goalTolerance * scale;
  out.maxTurn = std::min(std::numbers::pi, turnPerKm * out.step);
  return out;
}

/// The paper's pipeline once more, completed: the roadmap with the battlefield's border, APF
/// lengths scaled to the field, straight joins where an APF leg does not arrive, and a start or
/// goal on a kill circle first left along the radius.
Plan completedPipeline(const Planner& planner, const Vec2& start, const Vec2& goal,
                       double heading) {
  const ThreatField& field = planner.field();
  const double clearance = 1e-6 * std::max(field.battlefield.diagonal(), 1e-3);
  const Polyline startExit = leaveKillCircle(field, start, clearance);
  Polyline goalExit = leaveKillCircle(field, goal, clearance);
  const Vec2 s = startExit.empty() ? start : startExit.back();
  const Vec2 g = goalExit.empty() ? goal : goalExit.back();

  const VoronoiRoadmap map = withBorder(planner.roadmap(), field.battlefield);
  std::vector<CostParts> costs = planner.edgeCosts();
  size_t safe = planner.safeEdgeCount();
  for (size_t i = costs.size(); i < map.edges.size(); ++i) {
    costs.push_back(
        planner.costModel().segment(map.edgeStart(map.edges[i]), map.edgeEnd(map.edges[i])));
    safe += costs.back().lethal ? 0 : 1;
  }
  std::vector<std::pair<uint32_t, uint32_t>> ends;
  std::vector<double> weights;
  for (size_t i = 0; i < map.edges.size(); ++i) {
    ends.emplace_back(map.edges[i].a, map.edges[i].b);
    weights.push_back(costs[i].weighted(planner.params().k));
  }
  const Graph graph(static_cast<uint32_t>(map.nodes.size()), ends, weights);
  const ApfParams apf = scaledApf(planner.params().apf, field.battlefield);
  const ThreatIndex index(field, apf.rho0);
  PipelineInputs in{map, RoadmapCosts(costs, graph), safe, apf, index};
  in.straightJoins = true;
  Plan plan = PaperPipeline(planner, in).plan(s, g, startExit.empty() ? heading : NAN);
  if (plan.status != PlanStatus::Found) return plan;
  // The radial steps off the circles join the first and last parts.
  // A radial step touches its circle at the end on it (leaveKillCircle checked the rest): costed
  // as a piece of that length, with its share of a SAM term, not as a lethal segment.
  auto stepCost = [&](const Polyline& step) {
    CostParts c = planner.costModel().segment(step.front(), step.back());
    c.sam *= c.fuel / planner.costPieceLength();
    c.lethal = false;
    return c;
  };
  if (!startExit.empty()) {
    Polyline& first = plan.parts.front().points;
    first.insert(first.begin(), start);
    plan.parts.front().cost += stepCost(startExit);
  }
  if (!goalExit.empty()) {
    plan.parts.back().points.push_back(goal);
    plan.parts.back().cost += stepCost(goalExit);
  }
  finishPlan(field, plan, &planner.threatIndex());
  return plan;
}

}  // namespace

Plan planPaper(const Planner& planner, const Vec2& start, const Vec2& goal, double heading) {
  Plan plan = planPaperPipeline(planner, start, goal, heading);
  if (plan.found() || plan.status == PlanStatus::StartInKillZone ||
      plan.status == PlanStatus::GoalInKillZone)
    return plan;
  // The paper's own pipeline found no way. Where one exists it is found, without changing any
  // plan the pipeline finds: first the pipeline completed, then the corridor graph's route.
  const std::string why = plan.reason;
  Plan completed = completedPipeline(planner, start, goal, heading);
  if (completed.found()) {
    completed.fallback = "completed_roadmap";
    completed.reason = "the paper's pipeline: " + why;
    return completed;
  }
  const CorridorGraph& corridors = planner.corridors();
  const std::vector<CorridorRoute> routes = corridors.routes(start, goal, planner.params().k, 1);
  if (routes.empty()) {
    plan.reason = corridors.blocked(start, goal).reason;
    return plan;
  }
  Plan viaCorridor;
  viaCorridor.k = planner.params().k;
  const CostParts cost = polylineCost(planner.costModel(), planner.threatIndex(),
                                      routes.front().path, planner.costPieceLength());
  viaCorridor.parts = {PlanPart{PlanPart::Kind::Route, routes.front().path, cost, std::nullopt}};
  finishPlan(planner.field(), viaCorridor, &planner.threatIndex());
  viaCorridor.fallback = "corridor_graph";
  viaCorridor.reason = "the paper's pipeline: " + why;
  return viaCorridor;
}

}  // namespace uav::planner

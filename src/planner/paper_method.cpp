#include "planner/paper_method.h"

#include <algorithm>
#include <limits>
#include <map>
#include <tuple>

#include "planner/planner.h"

namespace uav::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Cost of the piece [from, to] of a roadmap edge. Fuel and radar are evaluated on the piece;
/// the SAM term of equation (2) is a per-edge quantity that does not scale with length, so a
/// piece carries the edge's SAM term in proportion to its length (two pieces sum to the edge,
/// and a zero-length piece is free).
CostParts edgePieceCost(const ThreatField& field, const Vec2& from, const Vec2& to,
                        const CostParts& edge) {
  CostParts c = segmentCost(field, from, to);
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

/// The paper's pipeline over one planner's shared parts.
class PaperPipeline {
 public:
  explicit PaperPipeline(const Planner& p) : p_(p), field_(p.field()), map_(p.roadmap()) {}

  Plan plan(const Vec2& start, const Vec2& goal, double initialHeading) const;

 private:
  std::vector<uint32_t> nearestEdges(const Vec2& p) const;
  std::vector<Connector> connectors(const Vec2& point, bool fromPoint, double heading) const;

  const Planner& p_;
  const ThreatField& field_;
  const VoronoiRoadmap& map_;
};

std::vector<uint32_t> PaperPipeline::nearestEdges(const Vec2& p) const {
  std::vector<std::pair<double, uint32_t>> byDistance;
  for (uint32_t i = 0; i < map_.edges.size(); ++i) {
    if (p_.edgeCosts()[i].lethal) continue;
    const RoadmapEdge& e = map_.edges[i];
    byDistance.emplace_back(distancePointSegment(map_.edgeStart(e), map_.edgeEnd(e), p), i);
  }
  const size_t keep = std::min(byDistance.size(), p_.params().connectorCandidates);
  std::partial_sort(byDistance.begin(), byDistance.begin() + keep, byDistance.end());
  std::vector<uint32_t> ids;
  for (size_t i = 0; i < keep; ++i) ids.push_back(byDistance[i].second);
  return ids;
}

std::vector<Connector> PaperPipeline::connectors(const Vec2& point, bool fromPoint,
                                                 double heading) const {
  // fromPoint: APF from the start to each nearby edge; otherwise from each edge near the goal
  // to the goal itself (the improved APF lets that goal sit close to a threat).
  const ApfParams& apfParams = p_.params().apf;
  std::vector<Connector> out;
  for (uint32_t edge : nearestEdges(point)) {
    const RoadmapEdge& e = map_.edges[edge];
    const Vec2 a = map_.edgeStart(e), b = map_.edgeEnd(e);
    const Vec2 join = closestPointOnSegment(a, b, point);
    ApfResult apf = fromPoint ? runApf(field_, p_.threatIndex(), apfParams, point, join, heading)
                              : runApf(field_, p_.threatIndex(), apfParams, join, point, NAN);
    if (apf.status != ApfStatus::Reached) continue;
    CostParts cost = polylineCost(field_, p_.threatIndex(), apf.path, p_.costPieceLength());
    if (cost.lethal) continue;
    const CostParts& whole = p_.edgeCosts()[edge];
    out.push_back({edge, join, std::move(apf), cost, edgePieceCost(field_, join, a, whole),
                   edgePieceCost(field_, join, b, whole)});
  }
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
  const std::vector<Connector> entries = connectors(start, true, initialHeading);
  const std::vector<Connector> exits =
      entries.empty() ? std::vector<Connector>{} : connectors(goal, false, NAN);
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
    const std::vector<ShortestPath> routes = dijkstra(p_.graph(), sources, targets);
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
            edgePieceCost(field_, entries[i].join, x.join, p_.edgeCosts()[x.edge]);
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
        routePart.cost = edgePieceCost(field_, in.join, out.join, p_.edgeCosts()[out.edge]);
      } else {
        const ShortestPath& r = *best.route;
        const RoadmapEdge& inEdge = map_.edges[in.edge];
        routePart.cost = r.nodes.front() == inEdge.a ? in.toA : in.toB;
        for (size_t i = 0; i < r.nodes.size(); ++i) {
          routePart.points.push_back(map_.nodes[r.nodes[i]]);
          if (i > 0) routePart.cost += p_.edgeCosts()[r.edges[i - 1]];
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
  if (p_.params().allowDirect || p_.safeEdgeCount() == 0) {
    ApfResult apf = runApf(field_, p_.threatIndex(), p_.params().apf, start, goal, initialHeading);
    if (apf.status == ApfStatus::Reached) {
      const CostParts cost = polylineCost(field_, p_.threatIndex(), apf.path, p_.costPieceLength());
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
    plan.reason = p_.safeEdgeCount() == 0 ? "no safe direct connector from the start to the goal"
                  : entries.empty()       ? "no connector from the start reaches the roadmap safely"
                  : exits.empty()         ? "no connector from the roadmap reaches the goal safely"
                                          : "the roadmap has no safe route between the connectors";
    return plan;
  }
  finishPlan(field_, plan);
  return plan;
}

}  // namespace

Plan planPaperPipeline(const Planner& planner, const Vec2& start, const Vec2& goal,
                       double heading) {
  return PaperPipeline(planner).plan(start, goal, heading);
}

Plan planPaper(const Planner& planner, const Vec2& start, const Vec2& goal, double heading) {
  return planPaperPipeline(planner, start, goal, heading);
}

}  // namespace uav::planner

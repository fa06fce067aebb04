#include "planner/planner.h"

#include <algorithm>
#include <limits>
#include <map>
#include <tuple>

#include "planner/threat_region.h"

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

}  // namespace

Planner::Planner(ThreatField field, PlannerParams params)
    : field_(std::move(field)),
      params_(params),
      roadmap_(VoronoiRoadmap::build(field_)),
      index_(field_, params_.apf.rho0) {
  edgeCosts_.reserve(roadmap_.edges.size());
  double safeLength = 0.0;
  for (const RoadmapEdge& e : roadmap_.edges) {
    edgeCosts_.push_back(segmentCost(field_, roadmap_.edgeStart(e), roadmap_.edgeEnd(e)));
    if (!edgeCosts_.back().lethal) {
      safeLength += edgeCosts_.back().fuel;
      ++safeEdgeCount_;
    }
  }
  if (params_.connectorPiece > 0.0) {
    pieceLength_ = params_.connectorPiece;
  } else if (safeEdgeCount_ > 0) {
    pieceLength_ = safeLength / static_cast<double>(safeEdgeCount_);
  }
  Polyline sites;
  for (size_t i = 0; i < field_.threatCount(); ++i) sites.push_back(field_.threatPosition(i));
  hull_ = convexHull(std::move(sites));
  setWeight(params_.k);
}

bool Planner::insideThreatRegion(const Vec2& p) const {
  return field_.battlefield.contains(p) && insideConvex(hull_, p);
}

void Planner::setWeight(double k) {
  params_.k = k;
  std::vector<std::pair<uint32_t, uint32_t>> ends;
  std::vector<double> weights;
  ends.reserve(roadmap_.edges.size());
  weights.reserve(roadmap_.edges.size());
  for (size_t i = 0; i < roadmap_.edges.size(); ++i) {
    ends.emplace_back(roadmap_.edges[i].a, roadmap_.edges[i].b);
    weights.push_back(edgeCosts_[i].weighted(k));  // lethal edges are infinite: left out
  }
  graph_ = Graph(static_cast<uint32_t>(roadmap_.nodes.size()), ends, weights);
}

std::vector<uint32_t> Planner::nearestEdges(const Vec2& p) const {
  std::vector<std::pair<double, uint32_t>> byDistance;
  for (uint32_t i = 0; i < roadmap_.edges.size(); ++i) {
    if (edgeCosts_[i].lethal) continue;
    const RoadmapEdge& e = roadmap_.edges[i];
    byDistance.emplace_back(distancePointSegment(roadmap_.edgeStart(e), roadmap_.edgeEnd(e), p), i);
  }
  const size_t keep = std::min(byDistance.size(), params_.connectorCandidates);
  std::partial_sort(byDistance.begin(), byDistance.begin() + keep, byDistance.end());
  std::vector<uint32_t> ids;
  for (size_t i = 0; i < keep; ++i) ids.push_back(byDistance[i].second);
  return ids;
}

std::vector<Planner::Connector> Planner::connectors(const Vec2& point, bool fromPoint,
                                                    double heading) const {
  // fromPoint: APF from the start to each nearby edge; otherwise from each edge near the goal
  // to the goal itself (the improved APF lets that goal sit close to a threat).
  std::vector<Connector> out;
  for (uint32_t edge : nearestEdges(point)) {
    const RoadmapEdge& e = roadmap_.edges[edge];
    const Vec2 a = roadmap_.edgeStart(e), b = roadmap_.edgeEnd(e);
    const Vec2 join = closestPointOnSegment(a, b, point);
    ApfResult apf = fromPoint ? runApf(field_, index_, params_.apf, point, join, heading)
                              : runApf(field_, index_, params_.apf, join, point, NAN);
    if (apf.status != ApfStatus::Reached) continue;
    CostParts cost = polylineCost(field_, index_, apf.path, pieceLength_);
    if (cost.lethal) continue;
    const CostParts& whole = edgeCosts_[edge];
    out.push_back({edge, join, std::move(apf), cost, edgePieceCost(field_, join, a, whole),
                   edgePieceCost(field_, join, b, whole)});
  }
  return out;
}

Plan Planner::plan(const Vec2& start, const Vec2& goal, double initialHeading) const {
  Plan plan;
  plan.k = params_.k;
  plan.startInsideThreatRegion = insideThreatRegion(start);
  plan.goalInsideThreatRegion = insideThreatRegion(goal);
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

  const double k = params_.k;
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
      const RoadmapEdge& e = roadmap_.edges[c.edge];
      for (const auto& [node, piece] : {std::pair{e.a, c.toA}, std::pair{e.b, c.toB}}) {
        const double label = c.cost.weighted(k) + piece.weighted(k);
        sources.push_back({node, label});
        auto it = entryAt.find(node);
        if (it == entryAt.end() || label < it->second.first) entryAt[node] = {label, i};
      }
    }
    std::vector<uint32_t> targets;
    for (const Connector& c : exits) {
      targets.push_back(roadmap_.edges[c.edge].a);
      targets.push_back(roadmap_.edges[c.edge].b);
    }
    std::sort(targets.begin(), targets.end());
    targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
    const std::vector<ShortestPath> routes = dijkstra(graph_, sources, targets);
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
      const RoadmapEdge& e = roadmap_.edges[x.edge];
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
        const CostParts piece = edgePieceCost(field_, entries[i].join, x.join, edgeCosts_[x.edge]);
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
      PlanPart routePart{PlanPart::Kind::Route, {in.join}, {}};
      if (best.route == nullptr) {
        routePart.points.push_back(out.join);
        routePart.cost = edgePieceCost(field_, in.join, out.join, edgeCosts_[out.edge]);
      } else {
        const ShortestPath& r = *best.route;
        const RoadmapEdge& inEdge = roadmap_.edges[in.edge];
        routePart.cost = r.nodes.front() == inEdge.a ? in.toA : in.toB;
        for (size_t i = 0; i < r.nodes.size(); ++i) {
          routePart.points.push_back(roadmap_.nodes[r.nodes[i]]);
          if (i > 0) routePart.cost += edgeCosts_[r.edges[i - 1]];
        }
        routePart.cost += best.exitViaA ? out.toA : out.toB;
        routePart.points.push_back(out.join);
        plan.routeNodes = r.nodes;
        plan.routeEdges = r.edges;
      }
      plan.parts = {PlanPart{PlanPart::Kind::StartConnector, in.apf.path, in.cost},
                    std::move(routePart),
                    PlanPart{PlanPart::Kind::GoalConnector, out.apf.path, out.cost}};
    }
  }

  // One APF leg from start to goal: when allowed, or when there is no usable roadmap at all.
  if (params_.allowDirect || safeEdgeCount_ == 0) {
    ApfResult apf = runApf(field_, index_, params_.apf, start, goal, initialHeading);
    if (apf.status == ApfStatus::Reached) {
      const CostParts cost = polylineCost(field_, index_, apf.path, pieceLength_);
      if (!cost.lethal && cost.weighted(k) < bestTotal) {
        bestTotal = cost.weighted(k);
        plan.parts = {PlanPart{PlanPart::Kind::Direct, std::move(apf.path), cost}};
        plan.routeNodes.clear();
        plan.routeEdges.clear();
      }
    }
  }

  if (plan.parts.empty()) {
    plan.status = PlanStatus::NoSafePath;
    plan.reason = safeEdgeCount_ == 0 ? "no safe direct connector from the start to the goal"
                  : entries.empty()   ? "no connector from the start reaches the roadmap safely"
                  : exits.empty()     ? "no connector from the roadmap reaches the goal safely"
                                      : "the roadmap has no safe route between the connectors";
    return plan;
  }

  for (const PlanPart& part : plan.parts) {
    plan.cost += part.cost;
    for (const Vec2& p : part.points)
      if (plan.path.empty() || plan.path.back() != p) plan.path.push_back(p);
  }
  plan.total = plan.cost.weighted(k);
  plan.minRadarMargin = field_.radarMargin(plan.path);
  plan.status = plan.minRadarMargin > 0.0 ? PlanStatus::Found : PlanStatus::NoSafePath;
  if (!plan.found()) plan.reason = "internal: the joined path touches a kill zone";
  return plan;
}

}  // namespace uav::planner

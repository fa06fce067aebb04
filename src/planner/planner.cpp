#include "planner/planner.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <tuple>

#include "planner/threat_region.h"

namespace uav::planner {

Planner::Planner(ThreatField field, PlannerParams params)
    : field_(std::move(field)), params_(params), roadmap_(VoronoiRoadmap::build(field_)) {
  edgeCosts_.reserve(roadmap_.edges.size());
  nodeUsable_.assign(roadmap_.nodes.size(), 0);
  double safeLength = 0.0;
  size_t safeCount = 0;
  for (const RoadmapEdge& e : roadmap_.edges) {
    edgeCosts_.push_back(segmentCost(field_, roadmap_.edgeStart(e), roadmap_.edgeEnd(e)));
    if (!edgeCosts_.back().lethal) {
      nodeUsable_[e.a] = nodeUsable_[e.b] = 1;
      safeLength += edgeCosts_.back().fuel;
      ++safeCount;
    }
  }
  if (params_.connectorPiece > 0.0) {
    pieceLength_ = params_.connectorPiece;
  } else if (safeCount > 0) {
    pieceLength_ = safeLength / static_cast<double>(safeCount);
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

std::vector<uint32_t> Planner::nearestNodes(const Vec2& p) const {
  std::vector<uint32_t> ids;
  for (uint32_t i = 0; i < roadmap_.nodes.size(); ++i)
    if (nodeUsable_[i]) ids.push_back(i);
  const size_t keep = std::min(ids.size(), params_.connectorCandidates);
  std::partial_sort(ids.begin(), ids.begin() + keep, ids.end(), [&](uint32_t a, uint32_t b) {
    return std::make_pair((roadmap_.nodes[a] - p).squaredNorm(), a) <
           std::make_pair((roadmap_.nodes[b] - p).squaredNorm(), b);
  });
  ids.resize(keep);
  return ids;
}

std::vector<Planner::Connector> Planner::connectors(const Vec2& from, const Vec2& to,
                                                    bool towardsGraph, double heading) const {
  // towardsGraph: APF from `from` to each candidate node near it; otherwise from each
  // candidate node near `to` to `to` itself (the improved APF lets that goal sit near a threat).
  std::vector<Connector> out;
  for (uint32_t node : nearestNodes(towardsGraph ? from : to)) {
    const Vec2 a = towardsGraph ? from : roadmap_.nodes[node];
    const Vec2 b = towardsGraph ? roadmap_.nodes[node] : to;
    ApfResult apf = runApf(field_, params_.apf, a, b, towardsGraph ? heading : NAN);
    if (apf.status != ApfStatus::Reached) continue;
    CostParts cost = polylineCost(field_, apf.path, pieceLength_);
    if (cost.lethal) continue;
    out.push_back({node, std::move(apf), cost});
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
  double bestTotal = std::numeric_limits<double>::infinity();

  // Candidate 1: through the roadmap. One multi-source Dijkstra: every entry node starts with
  // the weighted cost of its start connector; every exit node adds its goal connector's cost.
  const std::vector<Connector> entries = connectors(start, goal, true, initialHeading);
  const std::vector<Connector> exits = entries.empty() ? std::vector<Connector>{}
                                                       : connectors(start, goal, false, NAN);
  if (!exits.empty()) {
    std::vector<Source> sources;
    for (const Connector& c : entries) sources.push_back({c.node, c.cost.weighted(k)});
    std::vector<uint32_t> targets;
    for (const Connector& c : exits) targets.push_back(c.node);
    const std::vector<ShortestPath> routes = dijkstra(graph_, sources, targets);

    size_t bestExit = SIZE_MAX;
    for (size_t i = 0; i < exits.size(); ++i) {
      if (routes[i].status != SearchStatus::Found) continue;
      const double total = routes[i].cost + exits[i].cost.weighted(k);
      if (total < bestTotal) {  // strict: ties keep the nearer (earlier) exit
        bestTotal = total;
        bestExit = i;
      }
    }
    if (bestExit != SIZE_MAX) {
      const ShortestPath& route = routes[bestExit];
      const Connector* entry = nullptr;
      for (const Connector& c : entries)
        if (c.node == route.nodes.front()) entry = &c;

      PlanPart startPart{PlanPart::Kind::StartConnector, entry->apf.path, entry->cost};
      PlanPart routePart{PlanPart::Kind::Route, {}, {}};
      routePart.points.push_back(roadmap_.nodes[route.nodes.front()]);
      for (size_t i = 0; i < route.edges.size(); ++i) {
        routePart.points.push_back(roadmap_.nodes[route.nodes[i + 1]]);
        routePart.cost += edgeCosts_[route.edges[i]];
      }
      PlanPart goalPart{PlanPart::Kind::GoalConnector, exits[bestExit].apf.path, exits[bestExit].cost};
      plan.parts = {std::move(startPart), std::move(routePart), std::move(goalPart)};
      plan.routeNodes = route.nodes;
      plan.routeEdges = route.edges;
    }
  }

  // Candidate 2: one APF leg from start to goal, when allowed or when there is no roadmap.
  if (params_.allowDirect || nodeUsable_.end() == std::find(nodeUsable_.begin(), nodeUsable_.end(), 1)) {
    ApfResult apf = runApf(field_, params_.apf, start, goal, initialHeading);
    if (apf.status == ApfStatus::Reached) {
      const CostParts cost = polylineCost(field_, apf.path, pieceLength_);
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
    plan.reason = entries.empty() ? "no connector from the start reaches the roadmap safely"
                  : exits.empty() ? "no connector from the roadmap reaches the goal safely"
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

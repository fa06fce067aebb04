#include "sim/json_report.h"

namespace uav::sim {

using nlohmann::json;

json pointJson(const planner::Vec2& p) {
  return json::array({p.x(), p.y()});
}

json costJson(const planner::CostParts& c, double k) {
  json j{{"fuel", c.fuel}, {"radar", c.radar}, {"sam", c.sam}};
  j["threat"] = c.lethal ? json(nullptr) : json(c.radar + c.sam);
  j["total"] = c.lethal ? json(nullptr) : json(c.weighted(k));
  if (c.lethal) j["lethal"] = true;
  return j;
}

json planJson(const planner::Plan& plan, bool withPath) {
  json j{{"method", std::string(toString(plan.method))},
         {"status", std::string(toString(plan.status))},
         {"k", plan.k}};
  if (!plan.reason.empty()) j["reason"] = plan.reason;
  if (!plan.fallback.empty()) j["fallback"] = plan.fallback;
  j["start_inside_threat_region"] = plan.startInsideThreatRegion;
  j["goal_inside_threat_region"] = plan.goalInsideThreatRegion;
  if (!plan.found()) return j;
  j["cost"] = costJson(plan.cost, plan.k);
  if (plan.costFine) j["cost_fine"] = costJson(*plan.costFine, plan.k);
  j["length_km"] = plan.length();
  j["min_radar_margin_km"] = plan.minRadarMargin;
  json parts = json::array();
  for (const planner::PlanPart& part : plan.parts) {
    json p{{"kind", std::string(toString(part.kind))},
           {"length_km", part.cost.fuel},
           {"points", part.points.size()},
           {"cost", costJson(part.cost, plan.k)}};
    if (part.costFine) p["cost_fine"] = costJson(*part.costFine, plan.k);
    parts.push_back(std::move(p));
  }
  j["parts"] = parts;
  j["route_nodes"] = plan.routeNodes;
  j["route_edges"] = plan.routeEdges;
  if (withPath) {
    json path = json::array();
    for (const planner::Vec2& p : plan.path) path.push_back(pointJson(p));
    j["path"] = path;
  }
  return j;
}

namespace {

json roadmapEdgeJson(const planner::Planner& planner, size_t i) {
  const planner::RoadmapEdge& e = planner.roadmap().edges[i];
  return {{"a", e.a},
          {"b", e.b},
          {"generators",
           {planner.field().threatOfGenerator(e.generatorA),
            planner.field().threatOfGenerator(e.generatorB)}},
          {"lethal", planner.edgeCosts()[i].lethal},
          {"cost", costJson(planner.edgeCosts()[i], planner.params().k)}};
}

}  // namespace

json roadmapJson(const planner::Planner& planner) {
  const planner::VoronoiRoadmap& map = planner.roadmap();
  json vertices = json::array();
  for (const planner::Vec2& p : map.nodes) vertices.push_back(pointJson(p));
  json edges = json::array();
  for (size_t i = 0; i < map.edges.size(); ++i) edges.push_back(roadmapEdgeJson(planner, i));
  return {{"vertices", vertices}, {"edges", edges}};
}

void writeRoadmapJson(JsonStreamWriter& out, const planner::Planner& planner) {
  const planner::VoronoiRoadmap& map = planner.roadmap();
  out.beginObject();  // the keys in roadmapJson's (sorted) order
  out.key("edges");
  out.beginArray();
  for (size_t i = 0; i < map.edges.size(); ++i) out.value(roadmapEdgeJson(planner, i));
  out.end();
  out.key("vertices");
  out.beginArray();
  for (const planner::Vec2& p : map.nodes) out.value(pointJson(p));
  out.end();
  out.end();
}

}  // namespace uav::sim

#pragma once
/// JSON views of planner results, shared by `uavsim plan --json` and the run summary.
#include <nlohmann/json.hpp>

#include "planner/planner.h"
#include "sim/json_stream.h"

namespace uav::sim {

/// {"fuel", "radar", "sam", "threat", "total"}; threat and total are null when lethal
/// (JSON has no infinity).
nlohmann::json costJson(const planner::CostParts& cost, double k);

/// A plan: status, reason, k, cost, length_km, min_radar_margin_km, parts, route nodes and,
/// when withPath, the path as [[x, y], ...] in km.
nlohmann::json planJson(const planner::Plan& plan, bool withPath);

/// The roadmap: {"vertices": [[x, y], ...], "edges": [{"a", "b", "generators", "lethal",
/// "cost"}, ...]}.
nlohmann::json roadmapJson(const planner::Planner& planner);

/// The same roadmap written into `out` edge by edge and vertex by vertex, byte for byte as
/// roadmapJson's dump, without ever holding it whole (375,000 edges at 100,000 radars).
void writeRoadmapJson(JsonStreamWriter& out, const planner::Planner& planner);

/// A point as [x, y].
nlohmann::json pointJson(const planner::Vec2& p);

}  // namespace uav::sim

#pragma once
/// What every export of a run draws, in one order, on the ground: the flown track and the plans
/// (mapped from the battlefield's km), each threat's lifetime as a point with its kill zone or
/// engagement range as a geodesic circle, the targets, their moves and the hits
/// (docs/export.md); for a team's run, each UAV's track, plans and hits, then the field once.
/// The GeoJSON and KML writers only print these.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "geo/geo_reference.h"
#include "geo/run_record.h"
#include "geo/team_record.h"

namespace uav::geo {

enum class GeometryType { Point, LineString, Polygon };
enum class FieldType { String, Integer, Real };

/// A property of a kind of feature and the type every value of it has (or null).
struct Field {
  const char* name;
  FieldType type;
};

/// Whose run an export draws: a lone UAV's, or a team's, whose UAV features (flown_track,
/// plan, hit) carry the UAV's id as `uav` after `kind` (and its flown_track the UAV's `status`
/// after that); the field's features (threats, targets, moves) are alike in both.
enum class Crew { Lone, Team };

/// The kinds of feature an export holds, in the order they come.
const std::vector<std::string>& featureKinds();
/// The properties of a kind, in order ("kind" first); empty for an unknown kind.
const std::vector<Field>& fieldsOf(const std::string& kind, Crew crew = Crew::Lone);

struct Feature {
  std::string kind;
  std::string id;  ///< unique in the export; only threats and their circles have one
  GeometryType type = GeometryType::Point;
  std::vector<LatLon> coordinates;    ///< in printed degrees; a Polygon's ring closed
  nlohmann::ordered_json properties;  ///< fieldsOf(kind), in that order, each present (or null)
  std::optional<double> beginS;       ///< the span it exists in, s from the mission's start
  std::optional<double> endS;
  std::optional<double> atS;  ///< the moment it happened (a target's move, a hit)
};

/// How far a chord between two points of a mapped line may stray from the mapped line, m.
inline constexpr double kMappedChordToleranceM = 1.0;

/// A line in km on the ground: each point mapped, and points added between two whose chord
/// strays more than kMappedChordToleranceM from the image of the straight km segment (both
/// the straight line in longitude and latitude and the geodesic between them: what GIS tools
/// and Google Earth draw). The points given are all kept, in printed degrees.
std::vector<LatLon> mapLine(const std::vector<planner::Vec2>& km, const GeoReference& geo);

/// The flown track from the start: the scenario's start, then track.csv's rows.
std::vector<planner::Vec2> flownTrack(const RunRecord& run);
/// The first plan with a path, in km; empty when none has one.
std::vector<planner::Vec2> firstPlanPath(const RunRecord& run);

/// Every feature of the run: the flown track, the plans, each threat lifetime's point followed by
/// its circle, the targets, their moves, the hits.
std::vector<Feature> runFeatures(const RunRecord& run, const GeoReference& geo);

/// A team's features: each UAV's, in the scenario's order, drawn as a lone UAV's are (its flown
/// track, its plans, its hits; each tagged with the UAV), then the field's (each threat
/// lifetime's point followed by its circle, the targets, their moves), once.
struct TeamFeatures {
  struct Uav {
    std::string id;
    std::vector<Feature> features;
  };
  std::vector<Uav> uavs;
  std::vector<Feature> field;
};
TeamFeatures teamFeatures(const TeamRecord& team, const GeoReference& geo);

}  // namespace uav::geo

#pragma once
/// A scenario: everything a run needs, loaded from JSON (docs/scenario-format.md) and validated.
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/errors.h"
#include "planner/planner.h"
#include "planner/threat_field.h"

namespace uav::sim {

using planner::Vec2;

/// A UAV at the start of the mission.
struct UavSpec {
  std::string id = "UAV";   ///< a team's names its UAVs; a lone `uav` is "UAV"
  Vec2 start{0.0, 0.0};     ///< km
  double headingRad = NAN;  ///< initial heading; NaN = towards the first plan
  double speed = 0.25;      ///< km/s
  double maxTurnRad =
      std::numbers::pi / 3.0;      ///< largest heading change per km flown (paper: 60 degrees)
  double hitRadius = 2.0;          ///< a target within this distance is hit, km
  double sensingRange = INFINITY;  ///< target moves farther than this are not seen, km
  /// The speeds it may fly to keep a simultaneous attack's time, km/s; both `speed` unless
  /// the file gives speed_range_km_s (minSpeed <= speed <= maxSpeed).
  double minSpeed = 0.25;
  double maxSpeed = 0.25;
};

/// One discrete move of a target: at a time, either to a point or a distance along a heading.
struct TargetMove {
  double atTime = 0.0;        ///< s
  std::optional<Vec2> to;     ///< km; set, or direction + distance
  double directionRad = 0.0;  ///< heading of the move, rad (x axis = 0, ccw)
  double distance = 0.0;      ///< km

  /// Where the move takes a target that is at `from`.
  Vec2 destination(const Vec2& from) const {
    return to ? *to : Vec2(from + distance * Vec2(std::cos(directionRad), std::sin(directionRad)));
  }
};

struct TargetSpec {
  std::string id;
  Vec2 position{0.0, 0.0};        ///< initial position, km
  std::vector<TargetMove> moves;  ///< sorted by time
  /// A team's target may need several UAVs at once: they reach it within windowS of each other
  /// (docs/teams.md). A lone UAV's targets need one.
  int requiredUavs = 1;
  double windowS = 10.0;
};

/// Timed events beyond target moves (their effect: sim::World, and team::TeamWorld for the
/// team's UavLost and AddTarget).
struct ThreatEvent {
  enum class Kind { AddRadar, AddSam, Remove, SetWeight, UavLost, AddTarget };
  Kind kind = Kind::SetWeight;
  double atTime = 0.0;   ///< s
  planner::Radar radar;  ///< AddRadar
  planner::SamSite sam;  ///< AddSam
  std::string threatId;  ///< Remove: id of a radar or SAM site
  double k = 0.5;        ///< SetWeight
  std::string uavId;     ///< UavLost: the UAV lost
  TargetSpec target;     ///< AddTarget: the target that appears (its moves come after)
};

enum class TargetOrder { Scenario, LeastCost };

struct SimSpec {
  double dt = 4.0;           ///< s per step
  double timeLimit = 1.0e5;  ///< s
  TargetOrder order = TargetOrder::Scenario;
};

/// Render settings: what the figures of a run draw (docs/scenario-format.md, render).
struct RenderSpec {
  int width = 1024;
  int height = 1024;
  std::string title;  ///< empty = the scenario name
};

/// What a team minimises when it allocates targets (team::Objective).
enum class TeamObjective { TotalCost, Makespan };
/// Who learns of a target's move: every UAV when one sees it (shared), or only the UAVs that
/// see it themselves (private).
enum class TeamSensing { Shared, Private };
/// How the team allocates: exact up to 10 targets then fast (auto), or always one of them.
enum class TeamAllocationMethod { Auto, Exact, Fast };

/// The team's settings ("team" in the file; docs/scenario-format.md).
struct TeamSpec {
  TeamObjective objective = TeamObjective::TotalCost;
  double minSeparationKm = 1.0;  ///< flown tracks keep at least this apart
  TeamSensing sensing = TeamSensing::Shared;
  TeamAllocationMethod allocation = TeamAllocationMethod::Auto;
};

/// Where the battlefield lies on the Earth (optional): its origin (0, 0) km at a latitude and
/// longitude on WGS84, x east and y north (src/geo maps km to degrees and back).
struct GeoSpec {
  double latDeg = 0.0;
  double lonDeg = 0.0;
};

struct Scenario {
  std::string name;
  std::string description;
  std::string sourcePath;  ///< the file it was loaded from, for messages
  planner::ThreatField threats;
  /// The UAV (the paper's one; with a team, its first, so that one-UAV tools such as `plan`
  /// use it).
  UavSpec uav;
  /// Every UAV: {uav} for a file with "uav", the file's "uavs" for a team.
  std::vector<UavSpec> uavs;
  /// True when the file uses a team's keys ("uavs", "team", required_uavs above 1, a uav_lost
  /// or add_target event): the mission is flown by team::TeamWorld. Otherwise by sim::World,
  /// exactly as before teams.
  bool isTeam = false;
  TeamSpec team;
  std::vector<TargetSpec> targets;
  /// planner.apf.maxTurn is not read from the file: it is uav.maxTurnRad * apf.step (at
  /// most pi), so the APF connectors turn no sharper than the UAV can fly.
  planner::PlannerParams planner;
  std::vector<ThreatEvent> events;  ///< sorted by time, stable
  SimSpec sim;
  RenderSpec render;
  std::optional<GeoSpec> geo;  ///< "geo": for export to GIS and autopilot tools
};

/// The most radars and SAM sites a scenario may hold (together): loading, planning and drawing
/// are measured up to 100,000 (docs/performance.md); a million still loads and plans, in
/// minutes. Past it the loader says so (exit 2) rather than running out of memory or time.
inline constexpr size_t kMaxThreats = 1000000;
/// The most UAVs a team may have: allocation and separation are measured up to 20 UAVs
/// (bench_team); a hundred still allocate in seconds.
inline constexpr size_t kMaxUavs = 100;

/// Gain of a radar (km^4) and of a SAM site used when neither the threat nor the file's
/// "planner" section gives one (defined, and tuned, in scenario.cpp).
extern const double kDefaultRadarGainKm4;
extern const double kDefaultSamGain;

/// The text of a scenario file. Throws io::InputError "FILE: cannot read the file: REASON".
std::string readScenarioFile(const std::string& path);

/// Loads and validates a scenario file. Throws io::InputError listing every problem found
/// (unknown keys, wrong types, out-of-range values, with the JSON path of each).
Scenario loadScenario(const std::string& path);

/// Refuses, as the loader would have had the file chosen `method`, the settings of `method` that
/// cannot be used on this scenario (the grid method's planner.grid.cell_km): throws
/// io::InputError naming the file, the key and `how` the method was chosen (e.g. "--method").
void checkMethodSettings(planner::Method method, const Scenario& sc, const std::string& how);

/// What a scenario may hold (tests lower it to check the message past it).
struct ScenarioLimits {
  size_t maxThreats = kMaxThreats;
};

/// The same from JSON text; `sourceName` stands for the file in messages.
Scenario parseScenario(const std::string& jsonText, const std::string& sourceName,
                       const ScenarioLimits& limits = {});

}  // namespace uav::sim

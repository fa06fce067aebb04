#pragma once
/// A team's time-stepped world (docs/teams.md): several UAVs against the scenario's targets on
/// one shared roadmap. Every step each UAV senses, replans and flies as the paper's one does
/// (sim::World); beside that the team re-decides who attacks what whenever a target moves, is
/// hit or appears, a UAV is lost and the threats change, times the UAVs a target needs at once
/// to arrive within its window, and keeps its UAVs apart by timing. Everything is recorded.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/planner.h"
#include "scenario/scenario.h"
#include "sim/flight.h"
#include "sim/recording.h"
#include "team/allocation.h"
#include "team/separation.h"

namespace uav::team {

using planner::Vec2;

/// What became of one UAV.
enum class UavStatus {
  Flying,     ///< in the air (attacking, or waiting for work)
  Lost,       ///< a uav_lost event took it
  Destroyed,  ///< inside a kill zone: a radar popped up over it, or too close ahead
  Stuck,      ///< its turn limit kept it from its path; out of the mission where it stopped
  Done,       ///< nothing left for it to attack, nor to come: it left the field
};
std::string_view toString(UavStatus s);

/// One re-decision of the team's allocation, with what caused it and what it decided on.
struct AllocationRecord {
  double time = 0.0;         ///< s
  std::string cause;         ///< "start", "T2 moved", "T1 hit", "UAV-2 lost", "T7 appeared", ...
  std::string method;        ///< "exact" or "fast"
  std::vector<int> uavs;     ///< the UAVs allocated (index into the team)
  std::vector<int> targets;  ///< the attacks allocated (target index, per slot)
  /// costs[u][from][to]: UAV uavs[u]'s cost from its position (from = 0) or slot from - 1 to
  /// slot `to`; infinite where it cannot be flown (JSON null).
  std::vector<std::vector<std::vector<double>>> costs;
  std::vector<std::vector<int>> routes;  ///< per allocated UAV: target indices in order
  std::vector<int> unassigned;           ///< targets no UAV can reach now
  double value = 0.0;                    ///< the objective of the routes
  double allocationMs = 0.0;             ///< costs and allocation, wall time (not deterministic)
};

/// A target's attack by the UAVs it needs, as it happened.
struct AttackRecord {
  int target = 0;
  std::vector<int> uavs;          ///< in the order they arrived
  std::vector<double> arrivalsS;  ///< their arrival times
  double spreadS = 0.0;           ///< last arrival minus first
  bool withinWindow = true;       ///< spread <= the target's window_s
  double timeS = 0.0;             ///< when it was hit (the last arrival)
};

/// A team's target as the world knows it now.
struct TeamTarget {
  Vec2 position{0.0, 0.0};  ///< km, where it truly is
  bool present = true;      ///< false until its add_target event
  size_t nextMove = 0;
  bool hit = false;
  double hitTime = 0.0;
  std::vector<int> attackedBy;  ///< UAVs that arrived, in order
  std::vector<double> attackTimes;
  // Its simultaneous attack's timing (team::TeamWorld::synchroniseAttacks):
  double commonTimeS = NAN;  ///< the common time kept, s (NaN: none yet)
  int timingBreaks = 0;      ///< how often it could not be kept; past a bound, not timed
  int timedUavs = 0;         ///< its UAVs on their last leg to it when it was timed
};

/// One UAV of the team in flight.
struct TeamUav {
  sim::UavSpec spec;
  sim::FlightState flight;
  sim::FlightLimits limits;
  sim::PathFollower follower;
  UavStatus status = UavStatus::Flying;
  std::string statusReason;
  std::vector<int> route;    ///< its targets in attack order; the front is being attacked
  std::vector<Vec2> known;   ///< where it believes each target is
  std::vector<char> unseen;  ///< per target: moved, and it has not seen it
  int activePlanId = -1;     ///< into recording.replans
  bool legStarted = false;   ///< the current leg has its initial plan
  std::optional<sim::ReplanReason> pendingReplan;
  double speed = 0.25;        ///< km/s flown now, within its range
  int holdingCircles = 0;     ///< still to fly on this leg (simultaneous attack, separation)
  double holdingAtKm = -1.0;  ///< progress along the path where they start; < 0: at once
  int holdingSide = 1;
  int idleSide = 0;            ///< the side it circles on with nothing to fly (0: not circling)
  double holdingLeftKm = 0.0;  ///< of the circle being flown
  /// With nothing to attack: flying the follower's path to a place aside, clear of the others'
  /// ways (TeamWorld::moveAside), rather than circling where it is.
  bool movingAside = false;
  double lastSidestepS = -INFINITY;  ///< when it last stepped aside of its plan
  sim::Recording recording;          ///< its own track, plans, hits and events
  TimedTrack fineTrack;              ///< every sub-step, for the separation check
  double distanceFlown = 0.0;
  planner::CostParts flownCost;
  double minRadarMargin = INFINITY;
  double maxTurnPerKm = 0.0;
  bool lastSampleWritten = false;  ///< out of the air: its last track sample is recorded
};

/// How the team's run ended.
enum class TeamOutcome { Running, AllTargetsHit, TargetsUnreachable, TeamLost, TimeLimit };
std::string_view toString(TeamOutcome o);

struct TeamRecording {
  std::vector<AllocationRecord> allocations;
  std::vector<AttackRecord> attacks;
  std::vector<sim::TargetMoveRecord> moves;
  std::vector<sim::EventRecord> events;  ///< the team's: threat events, losses, conflicts
  std::vector<uint64_t> stateHashes;
  std::string outcomeReason;
};

class TeamWorld {
 public:
  /// Throws std::invalid_argument for a scenario with no UAV.
  explicit TeamWorld(sim::Scenario scenario);

  void step();
  TeamOutcome run();

  bool done() const { return outcome_ != TeamOutcome::Running; }
  TeamOutcome outcome() const { return outcome_; }
  double time() const { return time_; }
  size_t steps() const { return steps_; }
  const sim::Scenario& scenario() const { return scenario_; }
  const std::vector<TeamUav>& uavs() const { return uavs_; }
  const std::vector<TeamTarget>& targets() const { return targets_; }
  /// The scenario's targets, then the added ones as they appear (index = target index).
  const std::vector<sim::TargetSpec>& targetSpecs() const { return specs_; }
  const planner::Planner& planner() const { return *planner_; }
  const TeamRecording& recording() const { return recording_; }
  /// The separation of the flown tracks so far (every sub-step), against min_separation_km.
  SeparationReport separation() const;
  uint64_t stateHash() const;

 private:
  void applyEvents();
  void loseUav(size_t u, UavStatus how, const std::string& why);
  void destroyUavsInKillZones();
  void moveTargets();
  void sense();
  void reallocate();
  /// Times the UAVs of each target that needs several for what is left of their ways; `report`
  /// records an attack that cannot be timed (once, when something changed).
  void synchroniseAttacks(bool report);
  void separateByTiming();
  /// Every step, where two predicted ways would come too close: a UAV with nothing to attack
  /// moves aside, else one of them holds for a circle, else one steps aside of its plan; what
  /// none of it resolves is recorded.
  void keepApart();
  /// Its predicted positions every kPredictStepS over the next kPredictHorizonS, waiting
  /// `delayS` first; along `path` instead of what is left of its own, when given.
  std::vector<Vec2> predictedPositions(const TeamUav& uav, double delayS,
                                       const planner::Polyline* path = nullptr) const;
  static constexpr double kPredictHorizonS = 120.0;
  static constexpr double kPredictStepS = 2.0;
  /// Every flying UAV's predictedPositions now (empty for one out of the air).
  std::vector<std::vector<Vec2>> predictedWays() const;
  /// True when no other UAV's predicted way (of `ways`, predictedWays) comes within the
  /// separation and `radiusKm` plus its own turn circle of `centre` (a place for UAV u to
  /// circle at).
  bool clearOfOtherWays(size_t u, const Vec2& centre, double radiusKm,
                        const std::vector<std::vector<Vec2>>& ways) const;
  /// UAV u (nothing to attack) flies to the nearest place aside whose way keeps `roomKm` from
  /// the others' predicted `ways`; true when it found one.
  bool moveAside(size_t u, const std::vector<std::vector<Vec2>>& ways, double roomKm);
  /// UAV u (on its way) changes its plan to pass the point of its closest approach to another
  /// `roomKm` aside, when that is clear of the kill zones and of every other way (a replan of
  /// reason `separation`); true when it did. With `keepApproach`, only where it is back on its
  /// plan well before the plan's end.
  bool sidestep(size_t u, const std::vector<std::vector<Vec2>>& ways, double roomKm,
                bool keepApproach);
  /// At most one sidestep per UAV in this time, s: a new one waits for the last to be flown.
  static constexpr double kSidestepEveryS = 30.0;
  /// Unresolved conflicts are recorded once per pair in this time, s.
  static constexpr double kConflictReportEveryS = 60.0;
  std::vector<double> conflictReportedS_;  ///< per pair (i * n + j), when last recorded
  /// The way UAV `uav` has left to `target` of its route, km: what is left of its plan and
  /// holding circle, then straight between the targets before it (a lower bound).
  double wayLeft(const TeamUav& uav, int target) const;
  /// Where UAV u's plan to `target` ends: the target, or, for a target several UAVs strike,
  /// a point inside its hit circle spread across the way in from the others' (kAimAcross of
  /// the hit radius to either side), so that they part before they strike.
  Vec2 aimPoint(size_t u, int target) const;
  static constexpr double kAimAcross = 0.7;
  /// Replans UAV u when it has a reason to; true when it did.
  bool planIfNeeded(size_t u);
  void replan(size_t u, sim::ReplanReason reason);
  void fly(size_t u, double dt);
  /// Flies up to `distance` km along its follower's path, recording every sub-step; returns
  /// the distance flown. A UAV that flew into a kill zone is destroyed (out of the air); one
  /// its turn limit stopped has the follower's trouble set.
  double flyAlong(size_t u, double distance);
  /// Flies `distance` km on its holding circle (uav.holdingSide) at the turn limit.
  void flyCircle(TeamUav& uav, double distance);
  /// The side (+1 left, -1 right) whose turn circle keeps farther from borders and kill zones.
  int roomierSide(const TeamUav& uav) const;
  void detectAttacks(size_t u);
  /// True when the UAVs that are to join UAV u's attack on `target` can reach it within its
  /// window from now (or when none is on its way).
  bool partnersWithinWindow(size_t u, int target) const;
  void record();
  void checkEnd();
  void finish(TeamOutcome o, std::string reason);
  /// With its route done: leaves the field (UavStatus::Done, its track ends) when no target is
  /// left without a UAV and none is to come; true when it left.
  bool leaveIfNothingLeft(TeamUav& uav);
  /// True while an add_target event is still to come.
  bool targetsToCome() const;
  void requestAllocation(std::string cause);
  bool flying(size_t u) const { return uavs_[u].status == UavStatus::Flying; }

  sim::Scenario scenario_;
  std::unique_ptr<planner::Planner> planner_;
  std::vector<TeamUav> uavs_;
  std::vector<TeamTarget> targets_;
  std::vector<sim::TargetSpec> specs_;
  /// (uav, target) legs the planner found no path for, left out until the threats change.
  std::vector<std::pair<int, int>> unreachable_;
  std::optional<std::string> pendingAllocation_;
  /// Past this many breaks of its common time, a target's attack is not timed any more.
  static constexpr int kMaxTimingBreaks = 10;
  /// Events up to this index hold an add_target (targetsToCome), 0 when none does.
  size_t eventsBeforeLastTarget_ = 0;
  size_t nextEvent_ = 0;
  bool separated_ = false;  ///< the first plans were timed apart (separateByTiming)
  double time_ = 0.0;
  double dt_ = 4.0;
  size_t steps_ = 0;
  TeamOutcome outcome_ = TeamOutcome::Running;
  TeamRecording recording_;
};

}  // namespace uav::team

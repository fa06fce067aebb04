#pragma once
/// What a run leaves behind: every step's state, every replan and every target move.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "planner/plan.h"

namespace uav::sim {

using planner::Vec2;

/// Why a plan was made. Reallocated: a team gave the UAV another target; PathEnded: a team's
/// UAV reached its path's end short of its target (team::TeamWorld).
enum class ReplanReason {
  Initial,
  TargetMoved,
  TargetHit,
  WeightChanged,
  ThreatChanged,
  Reallocated,
  PathEnded,
  Separation  ///< a team's UAV stepped aside of its plan to keep apart from another
};
std::string_view toString(ReplanReason r);

/// One call of the planner during a run.
struct Replan {
  int id = 0;         ///< 0, 1, 2, ... in order; track samples refer to it
  double time = 0.0;  ///< s
  ReplanReason reason = ReplanReason::Initial;
  int target = -1;           ///< index into the scenario's targets
  bool initialOfLeg = true;  ///< the first plan of a leg (drawn green), else a replan (red)
  double planningMs = 0.0;   ///< wall time of the planner call; excluded from determinism
  Vec2 from{0.0, 0.0};       ///< km
  Vec2 goal{0.0, 0.0};       ///< km
  planner::Plan plan;
};

/// The UAV after one step.
struct TrackSample {
  double time = 0.0;        ///< s, at the end of the step
  Vec2 position{0.0, 0.0};  ///< km
  double heading = 0;       ///< rad
  int target = -1;          ///< target being attacked, -1 when none is left
  int planId = -1;          ///< the replan whose plan is being flown
};

/// A target's discrete move as it happened.
struct TargetMoveRecord {
  int target = 0;
  double time = 0.0;                  ///< s
  Vec2 from{0.0, 0.0}, to{0.0, 0.0};  ///< km
  bool seen = false;  ///< the UAV saw it (within sensing range) and, if attacking, replanned
  double seenTime = 0.0;
};

struct HitRecord {
  int target = 0;
  double time = 0.0;        ///< s
  Vec2 position{0.0, 0.0};  ///< the UAV's position at the hit, km
};

/// A timed event as it was applied.
struct EventRecord {
  double time = 0.0;
  std::string description;
};

/// The UAV inside a kill zone: a radar popped up with its kill zone over it (the UAV never flies
/// into one; by the paper's model a UAV inside a kill zone is destroyed).
struct DestructionRecord {
  double time = 0.0;        ///< s, the step the radar appeared at
  std::string threat;       ///< the radar's id
  Vec2 position{0.0, 0.0};  ///< the UAV's position, km
  double distance = 0.0;    ///< from the radar, km (less than its kill radius)
  double killRadius = 0.0;  ///< of the radar, km
};

/// How a run ended. New outcomes go last: the state hash holds the number.
enum class Outcome {
  Running,
  AllTargetsHit,
  NoSafePath,
  TimeLimit,
  Destroyed,
  Interrupted,
  UnreachableWithTurnLimit,  ///< the UAV's turn radius kept it from the target or the field
};
std::string_view toString(Outcome o);

struct Recording {
  std::vector<TrackSample> track;
  std::vector<Replan> replans;
  std::vector<TargetMoveRecord> moves;
  std::vector<HitRecord> hits;
  std::vector<EventRecord> events;
  std::vector<uint64_t> stateHashes;           ///< one per step, for determinism checks
  std::string outcomeReason;                   ///< why the run ended, for people
  std::optional<DestructionRecord> destroyed;  ///< set when the outcome is Destroyed
};

}  // namespace uav::sim

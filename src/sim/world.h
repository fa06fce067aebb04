#pragma once
/// The time-stepped world of the paper's section 4: targets move discretely, the UAV senses
/// the moves and replans at once, flies its plan within its turn limit, hits the targets in
/// turn; every step, replan and move is recorded.
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <unordered_map>

#include "planner/planner.h"
#include "scenario/scenario.h"
#include "sim/flight.h"
#include "sim/recording.h"

namespace uav::sim {

/// A target as the world knows it now.
struct TargetState {
  Vec2 position{0.0, 0.0};  ///< km, current (true) position
  Vec2 known{0.0, 0.0};     ///< km, where the UAV believes it is (its last seen position)
  size_t nextMove = 0;      ///< index of the scenario move still to happen
  bool hit = false;
  double hitTime = 0.0;        ///< s
  Vec2 hitPosition{0.0, 0.0};  ///< the UAV's position at the hit, km
  int movesSeen = 0;
  bool unseenMove = false;  ///< moved, and the UAV has not seen it yet
};

/// The named phases of a step, in the order they run.
enum class Phase { Events, Targets, Sensing, Planning, Motion, Hits, Recording, Count };
inline constexpr std::array<const char*, static_cast<size_t>(Phase::Count)> kPhaseNames = {
    "events", "targets", "sensing", "planning", "motion", "hits", "recording"};

class World {
 public:
  explicit World(Scenario scenario);

  /// Advances one step of dt seconds (the scenario's sim.dt by default).
  void step();
  void step(double dt);
  /// Steps until the run ends. Returns the outcome.
  Outcome run();
  /// The same, asking `keepGoing` before every step: when it says false the run stops there,
  /// every step done so far kept, and returns Outcome::Running; a later step() or run() goes on
  /// as if it had never stopped (the Python module stops on Ctrl-C this way).
  Outcome run(const std::function<bool()>& keepGoing);

  /// Changes k now, as a `set_k` event would (an operator's change of combat intention, e.g.
  /// from a viewer's slider): the graph is reweighted and the UAV replans at the next step
  /// with reason weight_changed. k is clamped to [0, 1].
  void requestWeight(double k);
  /// Ends the run now with outcome Interrupted (a signal during `uavsim run`); `why` names it.
  void interrupt(const std::string& why);

  bool done() const { return outcome_ != Outcome::Running; }
  Outcome outcome() const { return outcome_; }
  double time() const { return time_; }
  size_t steps() const { return steps_; }
  const Scenario& scenario() const { return scenario_; }
  const FlightState& uav() const { return uav_; }
  const std::vector<TargetState>& targets() const { return targets_; }
  /// Index of the target being attacked; -1 when none is left.
  int currentTarget() const { return current_; }
  const planner::Planner& planner() const { return *planner_; }
  const planner::ThreatField& threats() const { return planner_->field(); }
  double k() const { return planner_->params().k; }
  const Recording& recording() const { return recording_; }
  /// The replan being flown, or null before the first.
  const Replan* activePlan() const;
  /// Distance flown, km; threat cost met along the flown track (paper's terms), km and -.
  double distanceFlown() const { return distanceFlown_; }
  const planner::CostParts& flownCost() const { return flownCost_; }
  /// Smallest (distance to a radar - r0) along the flown track, km.
  double minRadarMargin() const { return minRadarMargin_; }
  /// Largest heading change per km flown, rad/km, over every sub-step.
  double maxTurnPerKm() const { return maxTurnPerKm_; }
  /// How many times the Voronoi roadmap was built (1 + one per threat change).
  int roadmapBuilds() const { return roadmapBuilds_; }
  /// Threat changes applied to the roadmap in place (large fields; Planner::apply).
  int roadmapUpdates() const { return roadmapUpdates_; }
  /// Wall time spent in each phase so far, ms (not part of the deterministic state).
  const std::array<double, static_cast<size_t>(Phase::Count)>& phaseMs() const { return phaseMs_; }
  /// Hash of the deterministic state (positions, headings, targets, plan ids, time).
  uint64_t stateHash() const;

 private:
  void applyEvents();
  /// After threat changes: a UAV inside a kill zone is destroyed (Outcome::Destroyed).
  bool checkDestroyed();
  /// The radar whose kill zone holds the UAV deepest, strictly beyond rounding; null if none.
  const planner::Radar* killZoneAroundUav() const;
  /// Ends the run with Outcome::Destroyed by `by` at `when` (s), the UAV where it is now.
  void destroy(const planner::Radar& by, double when, const std::string& how);
  void moveTargets();
  void sense();
  void planIfNeeded();
  /// Flies dt seconds along the plan. Returns true when the UAV flew into a kill zone it could
  /// not turn away from (a pop-up too close ahead): the run then ended there, time_ is the
  /// moment it entered.
  bool flyUav(double dt);
  /// Ends the run as UnreachableWithTurnLimit: the follower could not go on (its trouble()),
  /// with the turn radius the UAV has and the one it would have needed.
  void stopForTurnLimit();
  /// True when `r` appeared (an add_radar event) at or after the active plan was made.
  bool poppedUpSincePlan(const planner::Radar& r) const;
  void detectHits();
  void record();

  void rebuildPlanner(planner::ThreatField field);
  /// Plans to the current target; on failure tries the other remaining ones.
  void replan(ReplanReason reason);
  /// Chooses the next target to attack (scenario order or least cost); -1 when none left.
  int chooseNextTarget();
  void finish(Outcome o, std::string reason);

  Scenario scenario_;
  std::unique_ptr<planner::Planner> planner_;
  FlightState uav_;
  std::vector<TargetState> targets_;
  int current_ = -1;
  size_t nextEvent_ = 0;
  std::optional<ReplanReason> pendingReplan_;
  int activePlanId_ = -1;
  PathFollower follower_;
  int loiterEventPlan_ = -1;  ///< the plan whose loiter-and-approach the record has told
  std::unordered_map<std::string, double> radarAppeared_;  ///< pop-up radar id -> its time, s
  std::string turnLimitZone_;  ///< the known zone the turn limit would have flown it into
  FlightLimits limits_;
  double time_ = 0.0;
  double dt_ = 0.0;
  size_t steps_ = 0;
  Outcome outcome_ = Outcome::Running;
  Recording recording_;
  double distanceFlown_ = 0.0;
  planner::CostParts flownCost_;
  double minRadarMargin_ = INFINITY;
  double maxTurnPerKm_ = 0.0;
  int roadmapBuilds_ = 0;
  int roadmapUpdates_ = 0;
  bool legStarted_ = false;  ///< the current leg already has its initial plan
  std::array<double, static_cast<size_t>(Phase::Count)> phaseMs_{};
};

}  // namespace uav::sim

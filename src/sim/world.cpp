#include "sim/world.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "sim/threat_events.h"

namespace uav::sim {
namespace {

using Clock = std::chrono::steady_clock;

double msBetween(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

}  // namespace

std::string_view toString(ReplanReason r) {
  switch (r) {
    case ReplanReason::Initial:
      return "initial";
    case ReplanReason::TargetMoved:
      return "target_moved";
    case ReplanReason::TargetHit:
      return "target_hit";
    case ReplanReason::WeightChanged:
      return "weight_changed";
    case ReplanReason::ThreatChanged:
      return "threat_changed";
    case ReplanReason::Reallocated:
      return "reallocated";
    case ReplanReason::PathEnded:
      return "path_ended";
    case ReplanReason::Separation:
      return "separation";
  }
  return "unknown";
}

std::string_view toString(Outcome o) {
  switch (o) {
    case Outcome::Running:
      return "running";
    case Outcome::AllTargetsHit:
      return "all_targets_hit";
    case Outcome::NoSafePath:
      return "no_safe_path";
    case Outcome::TimeLimit:
      return "time_limit";
    case Outcome::Destroyed:
      return "destroyed";
    case Outcome::Interrupted:
      return "interrupted";
    case Outcome::UnreachableWithTurnLimit:
      return "unreachable_with_turn_limit";
  }
  return "unknown";
}

World::World(Scenario scenario) : scenario_(std::move(scenario)) {
  if (scenario_.isTeam)
    throw std::invalid_argument(
        scenario_.sourcePath +
        " is a team's scenario (uavs, team, required_uavs, uav_lost or add_target): only "
        "`uavsim run`, `render` and `view` (and Python's uavsim.World) fly a team so far "
        "(team::TeamWorld; docs/teams.md)");
  dt_ = scenario_.sim.dt;
  limits_.maxTurnPerKm = scenario_.uav.maxTurnRad;
  limits_.bounds = scenario_.threats.battlefield;
  limits_.arriveRadius = scenario_.uav.hitRadius;
  uav_.position = scenario_.uav.start;
  uav_.heading = scenario_.uav.headingRad;  // NaN: set by the first plan
  for (const TargetSpec& t : scenario_.targets) {
    TargetState s;
    s.position = s.known = t.position;
    targets_.push_back(s);
  }
  rebuildPlanner(scenario_.threats);
  current_ = chooseNextTarget();
  pendingReplan_ = ReplanReason::Initial;
  recording_.stateHashes.push_back(stateHash());
}

const Replan* World::activePlan() const {
  return activePlanId_ < 0 ? nullptr : &recording_.replans[activePlanId_];
}

void World::rebuildPlanner(planner::ThreatField field) {
  planner::PlannerParams params = scenario_.planner;
  if (planner_) params.k = planner_->params().k;  // a k change outlives threat changes
  planner_ = std::make_unique<planner::Planner>(std::move(field), params);
  ++roadmapBuilds_;
}

void World::step() {
  step(dt_);
}

void World::step(double dt) {
  if (done()) return;
  auto timed = [this](Phase phase, auto&& body) {
    const auto t0 = Clock::now();
    body();
    phaseMs_[static_cast<size_t>(phase)] += msBetween(t0, Clock::now());
  };
  timed(Phase::Events, [&] { applyEvents(); });
  if (done()) {  // destroyed by a pop-up: nothing moves or plans any more
    timed(Phase::Recording, [&] { record(); });
    ++steps_;
    return;
  }
  timed(Phase::Targets, [&] { moveTargets(); });
  timed(Phase::Sensing, [&] { sense(); });
  timed(Phase::Planning, [&] { planIfNeeded(); });
  if (!done()) {  // no safe path: the UAV holds where it is, outside every kill zone
    bool destroyed = false;
    timed(Phase::Motion, [&] { destroyed = flyUav(dt); });
    if (!destroyed) {  // destroyed: the run ended mid-step, where the UAV flew into a zone
      time_ += dt;     // motion spans [t, t + dt]; hits and the sample are at its end
      timed(Phase::Hits, [&] { detectHits(); });
    }
  }
  timed(Phase::Recording, [&] { record(); });
  ++steps_;
  if (!done() && time_ >= scenario_.sim.timeLimit - 1e-9) {
    finish(Outcome::TimeLimit,
           "the time limit of " + std::to_string(scenario_.sim.timeLimit) + " s was reached");
  }
}

Outcome World::run() {
  return run([] { return true; });
}

Outcome World::run(const std::function<bool()>& keepGoing) {
  // A bound on the loop besides the time limit, so no input can hang the program.
  const size_t maxSteps = static_cast<size_t>(scenario_.sim.timeLimit / dt_) + 2;
  while (!done() && steps_ <= maxSteps) {
    if (!keepGoing()) return outcome_;
    step();
  }
  if (!done()) finish(Outcome::TimeLimit, "step bound reached");
  return outcome_;
}

void World::requestWeight(double k) {
  if (done()) return;
  k = std::clamp(k, 0.0, 1.0);
  planner_->setWeight(k);
  recording_.events.push_back({time_, "k changes to " + std::to_string(k) + " (operator)"});
  if (!pendingReplan_) pendingReplan_ = ReplanReason::WeightChanged;
}

void World::applyEvents() {
  const std::vector<ThreatEvent>& events = scenario_.events;
  std::vector<planner::ThreatChange> changes;
  while (nextEvent_ < events.size() && events[nextEvent_].atTime <= time_ + 1e-9) {
    const ThreatEvent& e = events[nextEvent_++];
    recording_.events.push_back({time_, describe(e)});
    if (e.kind == ThreatEvent::Kind::AddRadar) radarAppeared_[e.radar.id] = time_;
    if (e.kind == ThreatEvent::Kind::SetWeight) {
      planner_->setWeight(e.k);
      if (!pendingReplan_) pendingReplan_ = ReplanReason::WeightChanged;
    }
    // (uav_lost and add_target are a team's: the constructor refuses a team.)
    if (auto c = threatChangeOf(e)) changes.push_back(std::move(*c));
  }
  if (!changes.empty()) {
    // All of a step's changes at once: a small field is rebuilt once, a large one changed in
    // place around each threat (Planner::apply).
    const planner::ThreatUpdate done = planner_->apply(changes);
    roadmapBuilds_ += done.rebuilds;
    roadmapUpdates_ += done.updates;
    if (checkDestroyed()) return;
    if (!pendingReplan_ || *pendingReplan_ == ReplanReason::WeightChanged)
      pendingReplan_ = ReplanReason::ThreatChanged;
  }
}

void World::interrupt(const std::string& why) {
  if (done()) return;
  char what[160];
  std::snprintf(what, sizeof what, "%s at t = %.0f s", why.c_str(), time_);
  finish(Outcome::Interrupted, what);
}

const planner::Radar* World::killZoneAroundUav() const {
  return deepestKillZone(planner_->field(), uav_.position);
}

bool World::checkDestroyed() {
  const planner::Radar* by = killZoneAroundUav();
  if (by == nullptr) return false;
  destroy(*by, time_, "radar " + by->id + " appeared with the UAV inside its kill zone");
  return true;
}

void World::destroy(const planner::Radar& by, double when, const std::string& how) {
  DestructionRecord d;
  d.time = when;
  d.threat = by.id;
  d.position = uav_.position;
  d.distance = (uav_.position - by.position).norm();
  d.killRadius = by.killRadius;
  recording_.destroyed = d;
  char what[320];
  std::snprintf(what, sizeof what,
                "the UAV was destroyed at t = %.0f s: %s (%.3f km from it, kill radius %.3f km)",
                when, how.c_str(), d.distance, by.killRadius);
  recording_.events.push_back({when, what});
  finish(Outcome::Destroyed, what);
}

void World::moveTargets() {
  for (size_t i = 0; i < targets_.size(); ++i) {
    TargetState& t = targets_[i];
    const std::vector<TargetMove>& moves = scenario_.targets[i].moves;
    while (!t.hit && t.nextMove < moves.size() && moves[t.nextMove].atTime <= time_ + 1e-9) {
      const TargetMove& m = moves[t.nextMove++];
      const Vec2 to = m.destination(t.position);
      recording_.moves.push_back({static_cast<int>(i), time_, t.position, to, false, 0.0});
      t.position = to;
      t.unseenMove = true;
    }
  }
}

void World::sense() {
  // Airborne detection sees a move when the UAV is within sensing range of where the target
  // went, or of where it believed the target was (it finds the place empty).
  const double range = scenario_.uav.sensingRange;
  for (size_t i = 0; i < targets_.size(); ++i) {
    TargetState& t = targets_[i];
    if (!t.unseenMove) continue;
    const double d =
        std::min((t.position - uav_.position).norm(), (t.known - uav_.position).norm());
    if (d > range) continue;
    t.unseenMove = false;
    t.known = t.position;
    for (TargetMoveRecord& m : recording_.moves) {
      if (m.target == static_cast<int>(i) && !m.seen) {
        m.seen = true;
        m.seenTime = time_;
        ++t.movesSeen;
      }
    }
    if (static_cast<int>(i) == current_ && !pendingReplan_)
      pendingReplan_ = ReplanReason::TargetMoved;
  }
}

void World::planIfNeeded() {
  if (!pendingReplan_ || current_ < 0) return;
  const ReplanReason reason = *pendingReplan_;
  pendingReplan_.reset();
  replan(reason);
}

int World::chooseNextTarget() {
  int best = -1;
  double bestCost = INFINITY;
  for (size_t i = 0; i < targets_.size(); ++i) {
    if (targets_[i].hit) continue;
    if (scenario_.sim.order == TargetOrder::Scenario) return static_cast<int>(i);
    const planner::Plan p = planner_->plan({uav_.position, targets_[i].known, uav_.heading});
    if (p.found() && p.total < bestCost) {  // strict: ties keep the scenario order
      bestCost = p.total;
      best = static_cast<int>(i);
    }
  }
  if (best < 0) {  // least_cost with nothing reachable: fall back to order, replan reports it
    for (size_t i = 0; i < targets_.size(); ++i)
      if (!targets_[i].hit) return static_cast<int>(i);
  }
  return best;
}

void World::replan(ReplanReason reason) {
  // Try the current target, then every other remaining one in order, before giving up.
  std::vector<int> order{current_};
  for (size_t i = 0; i < targets_.size(); ++i)
    if (!targets_[i].hit && static_cast<int>(i) != current_) order.push_back(static_cast<int>(i));

  std::string failures;
  for (int target : order) {
    Replan r;
    r.id = static_cast<int>(recording_.replans.size());
    r.time = time_;
    r.reason = reason;
    r.target = target;
    r.from = uav_.position;
    r.goal = targets_[target].known;
    const bool newLeg = target != current_ || !legStarted_;
    r.initialOfLeg = newLeg;
    r.plan = planner_->plan({uav_.position, r.goal, uav_.heading, /*yardstick=*/true});
    r.planningMs = r.plan.planningMs;
    const bool found = r.plan.found();
    if (!found)
      failures +=
          (failures.empty() ? "" : "; ") + scenario_.targets[target].id + ": " + r.plan.reason;
    recording_.replans.push_back(std::move(r));
    if (!found) continue;

    const Replan& ok = recording_.replans.back();
    current_ = target;
    legStarted_ = true;
    activePlanId_ = ok.id;
    follower_ = PathFollower(ok.plan.path);
    if (std::isnan(uav_.heading) && ok.plan.path.size() >= 2) {
      const Vec2 d = ok.plan.path[1] - ok.plan.path[0];
      uav_.heading = std::atan2(d.y(), d.x());
    }
    return;
  }
  finish(Outcome::NoSafePath, "no safe path to any remaining target (" + failures + ")");
}

bool World::flyUav(double dt) {
  const double distance = scenario_.uav.speed * dt;
  const double tol = planner_->field().battlefield.tolerance();
  double flown = 0.0;
  std::optional<double> enteredAfter;
  const planner::Radar* enteredZone = nullptr;
  const planner::CostModel model = planner_->costModel();
  const double piece = planner_->costPieceLength();
  const planner::ThreatIndex& index = planner_->threatIndex();
  follower_.fly(uav_, distance, limits_, index,
                [&](const FlightState& a, const FlightState& b, double turn, double ds) {
                  const double margin = index.radarMargin(a.position, b.position);
                  // The follower keeps out whenever a heading within the turn limit does; when
                  // none does, the UAV is inside now. (b is uav_ itself, which
                  // killZoneAroundUav looks at.) A radar that popped up since the plan was made
                  // too close ahead destroys it; a zone the plan knew is entered only because
                  // the turn limit could not follow the plan: the run ends before it
                  // (stopForTurnLimit), where the UAV was, and this sub-step is not flown.
                  const planner::Radar* zone = nullptr;
                  if (margin < -tol && index.radarMargin(b.position, b.position) < -tol)
                    zone = killZoneAroundUav();
                  if (zone != nullptr && !poppedUpSincePlan(*zone)) {
                    uav_ = a;
                    turnLimitZone_ = zone->id;
                    return false;
                  }
                  distanceFlown_ += ds;
                  planner::CostParts c = model.segment(a.position, b.position);
                  c.sam *= ds / piece;  // a flown piece of `piece` km carries one SAM term
                  flownCost_ += c;
                  minRadarMargin_ = std::min(minRadarMargin_, margin);
                  // The turn rate of this sub-step, rad per km flown (the limit is per km).
                  if (ds > 1e-9) maxTurnPerKm_ = std::max(maxTurnPerKm_, std::abs(turn) / ds);
                  flown += ds;
                  if (zone == nullptr) return true;
                  enteredZone = zone;
                  enteredAfter = flown / scenario_.uav.speed;
                  return false;
                });
  if (enteredAfter) {
    time_ += *enteredAfter;
    destroy(*enteredZone, time_,
            "it flew into the kill zone of radar " + enteredZone->id +
                ", which lay too close ahead to turn away from");
    return true;
  }
  if (follower_.loitered() && loiterEventPlan_ != activePlanId_) {
    loiterEventPlan_ = activePlanId_;
    char what[320];
    std::snprintf(what, sizeof what,
                  "%s lay inside the UAV's turn circle (radius %.3f km): it flies straight on "
                  "until it can turn onto it (loiter-and-approach)",
                  scenario_.targets[current_].id.c_str(), limits_.turnRadius());
    recording_.events.push_back({time_ + flown / scenario_.uav.speed, what});
  }
  if (follower_.trouble() != FlightTrouble::None || !turnLimitZone_.empty()) stopForTurnLimit();
  return false;
}

bool World::poppedUpSincePlan(const planner::Radar& r) const {
  const auto it = radarAppeared_.find(r.id);
  const Replan* plan = activePlan();
  return it != radarAppeared_.end() && (plan == nullptr || it->second >= plan->time);
}

void World::stopForTurnLimit() {
  const double radius = limits_.turnRadius();
  const double degPerKm = scenario_.uav.maxTurnRad * 180.0 / std::numbers::pi;
  const std::string& target = scenario_.targets[current_].id;
  char what[600];
  if (!turnLimitZone_.empty()) {
    std::snprintf(what, sizeof what,
                  "at t = %.0f s the UAV could not follow its path to %s without entering the "
                  "kill zone of radar %s: it turns at most %.6g deg/km, on a circle of radius "
                  "%.3f km, too wide for the path's turns there; it stopped outside the zone",
                  time_, target.c_str(), turnLimitZone_.c_str(), degPerKm, radius);
  } else if (follower_.trouble() == FlightTrouble::CannotStayInside) {
    const double fits = largestTurnRadiusInside(limits_.bounds, uav_);
    std::snprintf(what, sizeof what,
                  "at t = %.0f s the UAV could not follow its path to %s without leaving the "
                  "battlefield: it turns at most %.6g deg/km, on a circle of radius %.3f km; a "
                  "turn radius of at most %.3f km (max_turn_deg_per_km %.6g or more) would have "
                  "kept it inside there",
                  time_, target.c_str(), degPerKm, radius, fits,
                  fits > 0.0 ? 180.0 / (std::numbers::pi * fits) : INFINITY);
  } else {
    // The goal lies on the circle tangent to the heading of radius (x^2 + y^2) / (2 |y|); a
    // tighter turn reaches it by turning at once.
    const Vec2 to = targets_[current_].known - uav_.position;
    const double x = to.dot(Vec2(std::cos(uav_.heading), std::sin(uav_.heading)));
    const double y = std::abs(to.dot(Vec2(-std::sin(uav_.heading), std::cos(uav_.heading))));
    const double needed = y > 1e-12 ? (x * x + y * y) / (2.0 * y) : INFINITY;
    std::snprintf(what, sizeof what,
                  "at t = %.0f s the UAV had circled twice without getting on along "
                  "its path to %s or within its hit radius of %.6g km: it turns at most %.6g "
                  "deg/km, on a circle of radius %.3f km; from where it is, a turn radius of at "
                  "most %.3f km (max_turn_deg_per_km %.6g or more) would reach it",
                  time_, target.c_str(), scenario_.uav.hitRadius, degPerKm, radius, needed,
                  180.0 / (std::numbers::pi * needed));
  }
  recording_.events.push_back({time_, what});
  finish(Outcome::UnreachableWithTurnLimit, what);
}

void World::detectHits() {
  if (current_ < 0 || done()) return;
  TargetState& t = targets_[current_];
  if ((t.position - uav_.position).norm() > scenario_.uav.hitRadius) return;
  t.hit = true;
  t.hitTime = time_;
  t.hitPosition = uav_.position;
  recording_.hits.push_back({current_, t.hitTime, uav_.position});
  legStarted_ = false;
  current_ = chooseNextTarget();
  if (current_ < 0) {
    finish(Outcome::AllTargetsHit, "all targets hit");
  } else {
    pendingReplan_ = ReplanReason::TargetHit;
  }
}

void World::record() {
  recording_.track.push_back({time_, uav_.position, uav_.heading, current_, activePlanId_});
  recording_.stateHashes.push_back(stateHash());
}

void World::finish(Outcome o, std::string reason) {
  outcome_ = o;
  recording_.outcomeReason = std::move(reason);
}

uint64_t World::stateHash() const {
  StateHash f;
  f.num(time_);
  f.num(uav_.position.x());
  f.num(uav_.position.y());
  f.num(uav_.heading);
  f.num(static_cast<int64_t>(current_));
  f.num(static_cast<int64_t>(activePlanId_));
  f.num(static_cast<int64_t>(outcome_));
  for (const TargetState& t : targets_) {
    f.num(t.position.x());
    f.num(t.position.y());
    f.num(static_cast<int64_t>(t.hit));
  }
  return f.h;
}

}  // namespace uav::sim

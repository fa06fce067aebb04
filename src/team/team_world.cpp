#include "team/team_world.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "planner/fine_cost.h"
#include "planner/leg_costs.h"
#include "sim/formatted.h"
#include "sim/threat_events.h"
#include "team/arrival.h"
#include "team/deconflict.h"
#include "team/holding.h"
#include "team/lateral.h"
#include "team/path_along.h"
#include "team/slot_allocation.h"

namespace uav::team {
namespace {

using sim::ReplanReason;
using sim::ThreatEvent;

/// The length of the end of `path` inside the circle of `radius` about `centre`: from where the
/// path last enters it to its end (0 when the end is outside).
double lengthInside(const planner::Polyline& path, const Vec2& centre, double radius) {
  double inside = 0.0;
  for (size_t i = path.size(); i-- > 1;) {
    const Vec2 a = path[i - 1], b = path[i];
    if ((b - centre).norm() > radius) break;
    const double len = (b - a).norm();
    if ((a - centre).norm() <= radius) {
      inside += len;
      continue;
    }
    // Enters on this segment: |a + t (b - a) - centre| = radius, the larger root in [0, 1].
    const Vec2 d = b - a, f = a - centre;
    const double qa = d.squaredNorm(), qb = 2.0 * f.dot(d), qc = f.squaredNorm() - radius * radius;
    const double disc = std::max(0.0, qb * qb - 4.0 * qa * qc);
    const double t = qa > 0.0 ? std::clamp((-qb - std::sqrt(disc)) / (2.0 * qa), 0.0, 1.0) : 1.0;
    inside += (1.0 - t) * len;
    break;
  }
  return inside;
}

/// The least distance of two predicted ways, sample by sample (the same times).
double closestOf(const std::vector<Vec2>& a, const std::vector<Vec2>& b, size_t from = 0) {
  double d = INFINITY;
  for (size_t k = from; k < a.size() && k < b.size(); ++k) d = std::min(d, (a[k] - b[k]).norm());
  return d;
}

}  // namespace

std::string_view toString(UavStatus s) {
  switch (s) {
    case UavStatus::Flying:
      return "flying";
    case UavStatus::Lost:
      return "lost";
    case UavStatus::Destroyed:
      return "destroyed";
    case UavStatus::Stuck:
      return "unreachable_with_turn_limit";
    case UavStatus::Done:
      return "done";
  }
  return "unknown";
}

std::string_view toString(TeamOutcome o) {
  switch (o) {
    case TeamOutcome::Running:
      return "running";
    case TeamOutcome::AllTargetsHit:
      return "all_targets_hit";
    case TeamOutcome::TargetsUnreachable:
      return "targets_unreachable";
    case TeamOutcome::TeamLost:
      return "team_lost";
    case TeamOutcome::TimeLimit:
      return "time_limit";
  }
  return "unknown";
}

TeamWorld::TeamWorld(sim::Scenario scenario) : scenario_(std::move(scenario)) {
  if (scenario_.uavs.empty()) throw std::invalid_argument("a team needs at least one UAV");
  dt_ = scenario_.sim.dt;
  specs_ = scenario_.targets;
  for (const sim::TargetSpec& t : specs_) {
    TeamTarget target;
    target.position = t.position;
    targets_.push_back(target);
  }
  planner_ = std::make_unique<planner::Planner>(scenario_.threats, scenario_.planner);
  for (const sim::UavSpec& spec : scenario_.uavs) {
    TeamUav u;
    u.spec = spec;
    u.flight.position = spec.start;
    u.flight.heading = spec.headingRad;
    u.limits.maxTurnPerKm = spec.maxTurnRad;
    u.limits.bounds = scenario_.threats.battlefield;
    u.limits.arriveRadius = spec.hitRadius;
    u.speed = spec.speed;
    for (const sim::TargetSpec& t : specs_) u.known.push_back(t.position);
    u.unseen.assign(specs_.size(), 0);
    u.fineTrack.push_back({0.0, spec.start});
    uavs_.push_back(std::move(u));
  }
  for (size_t e = 0; e < scenario_.events.size(); ++e)
    if (scenario_.events[e].kind == ThreatEvent::Kind::AddTarget) eventsBeforeLastTarget_ = e + 1;
  pendingAllocation_ = "start";
  recording_.stateHashes.push_back(stateHash());
}

void TeamWorld::requestAllocation(std::string cause) {
  if (!pendingAllocation_) {
    pendingAllocation_ = std::move(cause);
  } else if (pendingAllocation_->find(cause) == std::string::npos) {
    *pendingAllocation_ += "; " + cause;
  }
}

void TeamWorld::step() {
  if (done()) return;
  applyEvents();
  moveTargets();
  sense();
  bool changed = false;
  if (pendingAllocation_) {
    reallocate();
    changed = true;
  }
  for (size_t u = 0; u < uavs_.size(); ++u) changed = planIfNeeded(u) || changed;
  // Every step: the flown ways drift from the planned ones (turns, steps), and the speeds are
  // set again for what is left of them.
  synchroniseAttacks(changed);
  if (!separated_ && !recording_.allocations.empty()) {
    separateByTiming();
    separated_ = true;
  }
  keepApart();
  for (size_t u = 0; u < uavs_.size(); ++u) fly(u, dt_);
  time_ += dt_;
  for (size_t u = 0; u < uavs_.size(); ++u) detectAttacks(u);
  record();
  ++steps_;
  checkEnd();
}

TeamOutcome TeamWorld::run() {
  const size_t maxSteps = static_cast<size_t>(scenario_.sim.timeLimit / dt_) + 2;
  while (!done() && steps_ <= maxSteps) step();
  if (!done()) finish(TeamOutcome::TimeLimit, "step bound reached");
  return outcome_;
}

void TeamWorld::applyEvents() {
  const std::vector<ThreatEvent>& events = scenario_.events;
  std::vector<planner::ThreatChange> changes;
  while (nextEvent_ < events.size() && events[nextEvent_].atTime <= time_ + 1e-9) {
    const ThreatEvent& e = events[nextEvent_++];
    if (auto c = sim::threatChangeOf(e)) changes.push_back(std::move(*c));
    if (e.kind != ThreatEvent::Kind::UavLost) recording_.events.push_back({time_, describe(e)});
    if (e.kind == ThreatEvent::Kind::SetWeight) {
      planner_->setWeight(e.k);
      requestAllocation("k changed");
      for (TeamUav& u : uavs_) u.pendingReplan = ReplanReason::WeightChanged;
    } else if (e.kind == ThreatEvent::Kind::UavLost) {
      for (size_t u = 0; u < uavs_.size(); ++u) {
        if (uavs_[u].spec.id == e.uavId && flying(u))
          loseUav(u, UavStatus::Lost, "UAV " + e.uavId + " is lost (uav_lost event)");
      }
    } else if (e.kind == ThreatEvent::Kind::AddTarget) {
      specs_.push_back(e.target);
      TeamTarget t;
      t.position = e.target.position;
      targets_.push_back(t);
      for (TeamUav& u : uavs_) {
        u.known.push_back(t.position);
        u.unseen.push_back(0);
      }
      requestAllocation(e.target.id + " appeared");
    }
  }
  if (changes.empty()) return;
  planner_->apply(changes);
  unreachable_.clear();  // the field changed: every leg may be flown again
  destroyUavsInKillZones();
  requestAllocation("threats changed");
  for (TeamUav& u : uavs_) u.pendingReplan = ReplanReason::ThreatChanged;
}

void TeamWorld::loseUav(size_t u, UavStatus how, const std::string& why) {
  TeamUav& uav = uavs_[u];
  uav.status = how;
  uav.statusReason = why;
  uav.route.clear();
  uav.recording.events.push_back({time_, why});
  uav.recording.outcomeReason = why;
  recording_.events.push_back({time_, why});
  requestAllocation("UAV " + uav.spec.id + " " + std::string(toString(how)));
}

void TeamWorld::destroyUavsInKillZones() {
  for (size_t u = 0; u < uavs_.size(); ++u) {
    if (!flying(u)) continue;
    const Vec2 p = uavs_[u].flight.position;
    const planner::Radar* r = sim::deepestKillZone(planner_->field(), p);
    if (r == nullptr) continue;
    const double d = (p - r->position).norm();
    uavs_[u].recording.destroyed = sim::DestructionRecord{time_, r->id, p, d, r->killRadius};
    char what[320];
    std::snprintf(what, sizeof what,
                  "UAV %s was destroyed at t = %.0f s: radar %s appeared with it inside its "
                  "kill zone (%.3f km from it, kill radius %.3f km)",
                  uavs_[u].spec.id.c_str(), time_, r->id.c_str(), d, r->killRadius);
    loseUav(u, UavStatus::Destroyed, what);
  }
}

void TeamWorld::moveTargets() {
  for (size_t i = 0; i < targets_.size(); ++i) {
    TeamTarget& t = targets_[i];
    const std::vector<sim::TargetMove>& moves = specs_[i].moves;
    while (!t.hit && t.nextMove < moves.size() && moves[t.nextMove].atTime <= time_ + 1e-9) {
      const sim::TargetMove& m = moves[t.nextMove++];
      const Vec2 to = m.destination(t.position);
      recording_.moves.push_back({static_cast<int>(i), time_, t.position, to, false, 0.0});
      t.position = to;
      for (TeamUav& u : uavs_) u.unseen[i] = 1;
    }
  }
}

void TeamWorld::sense() {
  const bool shared = scenario_.team.sensing == sim::TeamSensing::Shared;
  for (size_t i = 0; i < targets_.size(); ++i) {
    const TeamTarget& t = targets_[i];
    bool seen = false;
    for (size_t u = 0; u < uavs_.size(); ++u) {
      TeamUav& uav = uavs_[u];
      if (!flying(u) || !uav.unseen[i]) continue;
      const double d = std::min((t.position - uav.flight.position).norm(),
                                (uav.known[i] - uav.flight.position).norm());
      if (d > uav.spec.sensingRange) continue;
      seen = true;
      if (shared) break;
      uav.unseen[i] = 0;
      uav.known[i] = t.position;
      if (!uav.route.empty() && uav.route.front() == static_cast<int>(i) && !uav.pendingReplan)
        uav.pendingReplan = ReplanReason::TargetMoved;
    }
    if (!seen) continue;
    if (shared) {
      for (size_t u = 0; u < uavs_.size(); ++u) {
        TeamUav& uav = uavs_[u];
        uav.unseen[i] = 0;
        uav.known[i] = t.position;
        if (flying(u) && !uav.route.empty() && uav.route.front() == static_cast<int>(i) &&
            !uav.pendingReplan)
          uav.pendingReplan = ReplanReason::TargetMoved;
      }
    }
    for (sim::TargetMoveRecord& m : recording_.moves) {
      if (m.target == static_cast<int>(i) && !m.seen) {
        m.seen = true;
        m.seenTime = time_;
      }
    }
    if (!t.hit) requestAllocation(specs_[i].id + " moved");
  }
}

void TeamWorld::reallocate() {
  const auto t0 = std::chrono::steady_clock::now();
  AllocationRecord rec;
  rec.time = time_;
  rec.cause = *pendingAllocation_;
  pendingAllocation_.reset();

  // The attacks still wanted: a target needing r UAVs, of which a have arrived, is r - a slots.
  std::vector<int> slotTarget;
  std::vector<int> open;  // targets with a slot, in index order
  for (size_t i = 0; i < targets_.size(); ++i) {
    const TeamTarget& t = targets_[i];
    if (!t.present || t.hit) continue;
    const int need = specs_[i].requiredUavs - static_cast<int>(t.attackedBy.size());
    if (need <= 0) continue;
    open.push_back(static_cast<int>(i));
    for (int k = 0; k < need; ++k) slotTarget.push_back(static_cast<int>(i));
  }
  for (size_t u = 0; u < uavs_.size(); ++u)
    if (flying(u)) rec.uavs.push_back(static_cast<int>(u));
  rec.targets = slotTarget;

  const bool makespan = scenario_.team.objective == sim::TeamObjective::Makespan;
  LegCosts costs(rec.uavs.size(), slotTarget.size());
  for (size_t a = 0; a < rec.uavs.size(); ++a) {
    const TeamUav& uav = uavs_[rec.uavs[a]];
    // Each UAV's picture: under shared sensing every UAV knows the same.
    std::vector<Vec2> points{uav.flight.position};
    for (int t : open) points.push_back(uav.known[t]);
    const auto est = planner::legEstimates(*planner_, points);
    auto openIndex = [&](int target) {
      return static_cast<size_t>(std::find(open.begin(), open.end(), target) - open.begin()) + 1;
    };
    auto legCost = [&](size_t from, size_t to) {
      const planner::LegEstimate& e = est[from][to];
      return makespan ? e.lengthKm / uav.spec.speed : e.cost;
    };
    for (size_t s = 0; s < slotTarget.size(); ++s) {
      const int t = slotTarget[s];
      const bool refused = std::find(unreachable_.begin(), unreachable_.end(),
                                     std::make_pair(rec.uavs[a], t)) != unreachable_.end() ||
                           std::find(targets_[t].attackedBy.begin(), targets_[t].attackedBy.end(),
                                     rec.uavs[a]) != targets_[t].attackedBy.end();
      costs.setLeg(a, LegCosts::kStart, s, refused ? INFINITY : legCost(0, openIndex(t)));
      for (size_t f = 0; f < slotTarget.size(); ++f) {
        const bool same = slotTarget[f] == t;
        costs.setLeg(a, f, s,
                     refused || same ? INFINITY : legCost(openIndex(slotTarget[f]), openIndex(t)));
      }
    }
  }
  rec.costs.assign(rec.uavs.size(), {});
  for (size_t a = 0; a < rec.uavs.size(); ++a) {
    for (size_t from = 0; from <= slotTarget.size(); ++from) {
      std::vector<double> row;
      for (size_t to = 0; to < slotTarget.size(); ++to)
        row.push_back(costs.leg(a, from == 0 ? LegCosts::kStart : from - 1, to));
      rec.costs[a].push_back(std::move(row));
    }
  }

  const AllocationMethod method =
      scenario_.team.allocation == sim::TeamAllocationMethod::Exact  ? AllocationMethod::Exact
      : scenario_.team.allocation == sim::TeamAllocationMethod::Fast ? AllocationMethod::Fast
                                                                     : AllocationMethod::Auto;
  const SlotAllocation result = allocateSlots(
      costs, slotTarget, makespan ? Objective::Makespan : Objective::TotalCost, method);
  rec.method = result.method;
  rec.value = result.allocation.value;
  for (size_t s : result.allocation.unassigned) {
    const int t = slotTarget[s];
    if (std::find(rec.unassigned.begin(), rec.unassigned.end(), t) == rec.unassigned.end())
      rec.unassigned.push_back(t);
  }
  for (size_t a = 0; a < rec.uavs.size(); ++a) {
    std::vector<int> route;
    for (size_t s : result.allocation.routes[a]) route.push_back(slotTarget[s]);
    // Targets that need several UAVs are attacked in one order by every UAV (their index):
    // a UAV waiting at one for a partner that waits at another for it would wait for ever.
    std::vector<size_t> places;
    std::vector<int> shared;
    for (size_t k = 0; k < route.size(); ++k) {
      if (specs_[route[k]].requiredUavs < 2) continue;
      places.push_back(k);
      shared.push_back(route[k]);
    }
    std::sort(shared.begin(), shared.end());
    for (size_t k = 0; k < places.size(); ++k) route[places[k]] = shared[k];
    // A target some of its UAVs have struck already is finished first: its window runs.
    std::stable_partition(route.begin(), route.end(),
                          [&](int t) { return !targets_[t].attackedBy.empty(); });
    rec.routes.push_back(route);
    TeamUav& uav = uavs_[rec.uavs[a]];
    const int oldFront = uav.route.empty() ? -1 : uav.route.front();
    uav.route = route;
    if (route.empty() && leaveIfNothingLeft(uav)) {
    } else if (route.empty()) {
      uav.activePlanId = -1;
      uav.holdingCircles = 0;
      uav.legStarted = false;
    } else if (route.front() != oldFront) {
      uav.legStarted = false;
      uav.holdingCircles = 0;
      uav.speed = uav.spec.speed;
      uav.pendingReplan = oldFront < 0 && uav.recording.replans.empty() ? ReplanReason::Initial
                                                                        : ReplanReason::Reallocated;
    }
  }
  rec.allocationMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  recording_.allocations.push_back(std::move(rec));
}

bool TeamWorld::planIfNeeded(size_t u) {
  TeamUav& uav = uavs_[u];
  if (!flying(u) || uav.route.empty() || !uav.pendingReplan) return false;
  const ReplanReason reason = *uav.pendingReplan;
  uav.pendingReplan.reset();
  replan(u, reason);
  return true;
}

void TeamWorld::replan(size_t u, ReplanReason reason) {
  TeamUav& uav = uavs_[u];
  const int target = uav.route.front();
  sim::Replan r;
  r.id = static_cast<int>(uav.recording.replans.size());
  r.time = time_;
  r.reason = reason;
  r.target = target;
  r.from = uav.flight.position;
  r.goal = aimPoint(u, target);
  r.initialOfLeg = !uav.legStarted;
  r.plan = planner_->plan({r.from, r.goal, uav.flight.heading, /*yardstick=*/true});
  r.planningMs = r.plan.planningMs;
  const bool found = r.plan.found();
  const std::string why = r.plan.reason;
  uav.recording.replans.push_back(std::move(r));
  if (!found) {
    // This UAV cannot reach it now: the team decides again without that leg.
    unreachable_.emplace_back(static_cast<int>(u), target);
    uav.recording.events.push_back(
        {time_, "no safe path from UAV " + uav.spec.id + " to " + specs_[target].id + ": " + why});
    uav.route.clear();
    requestAllocation(specs_[target].id + " unreachable for " + uav.spec.id);
    return;
  }
  const sim::Replan& ok = uav.recording.replans.back();
  uav.legStarted = true;
  uav.activePlanId = ok.id;
  uav.follower = sim::PathFollower(ok.plan.path);
  uav.movingAside = false;
  uav.holdingCircles = 0;
  if (std::isnan(uav.flight.heading) && ok.plan.path.size() >= 2) {
    const Vec2 d = ok.plan.path[1] - ok.plan.path[0];
    uav.flight.heading = std::atan2(d.y(), d.x());
  }
}

Vec2 TeamWorld::aimPoint(size_t u, int target) const {
  const Vec2 at = uavs_[u].known[target];
  if (specs_[target].requiredUavs < 2 || scenario_.team.minSeparationKm <= 0.0) return at;
  // The UAVs to strike it, by their side of the mean way in: spread across it from one side of
  // the hit circle to the other, so that ways ending on one approach part before the strikes.
  std::vector<size_t> team;
  Vec2 in = Vec2::Zero();
  for (size_t o = 0; o < uavs_.size(); ++o) {
    const TeamUav& other = uavs_[o];
    if (!flying(o) ||
        std::find(other.route.begin(), other.route.end(), target) == other.route.end())
      continue;
    team.push_back(o);
    const Vec2 from = other.flight.position - at;
    if (from.norm() > 1e-9) in += from.normalized();
  }
  if (team.size() < 2 || in.norm() < 1e-9) return at;
  const Vec2 d = in.normalized();
  const Vec2 n(-d.y(), d.x());
  std::stable_sort(team.begin(), team.end(), [&](size_t a, size_t b) {
    return (uavs_[a].flight.position - at).dot(n) < (uavs_[b].flight.position - at).dot(n);
  });
  const size_t rank = static_cast<size_t>(std::find(team.begin(), team.end(), u) - team.begin());
  if (rank == team.size()) return at;
  const double across =
      2.0 * static_cast<double>(rank) / static_cast<double>(team.size() - 1) - 1.0;
  const Vec2 aim = at + across * kAimAcross * uavs_[u].spec.hitRadius * n;
  const bool clear = scenario_.threats.battlefield.contains(aim) &&
                     planner_->threatIndex().radarMargin(aim, aim) > 0.0;
  return clear ? aim : at;
}

double TeamWorld::wayLeft(const TeamUav& uav, int target) const {
  // The plan flown is that of the current leg unless a hit or a new allocation made it stale
  // (a new one comes at the next step): then straight from where it is.
  const bool planned = uav.activePlanId >= 0 && !uav.pendingReplan &&
                       uav.recording.replans[uav.activePlanId].target == uav.route.front();
  double left =
      planned
          ? std::max(0.0, planner::polylineLength(uav.follower.path()) - uav.follower.progress())
          : (uav.known[uav.route.front()] - uav.flight.position).norm();
  if (planned) {
    // A plan that ends at an aim point beside the target (aimPoint) strikes where it enters
    // the hit circle, as one that ends at the target does one hit radius before its end: the
    // difference is counted, so that both are timed to their strikes.
    const Vec2 target = uav.known[uav.route.front()];
    const planner::Polyline& path = uav.follower.path();
    if (!path.empty() && (path.back() - target).norm() > 1e-9)
      left += uav.spec.hitRadius - lengthInside(path, target, uav.spec.hitRadius);
  }
  left += uav.holdingLeftKm;
  // Beyond the current leg: straight between the targets it attacks first (a lower bound).
  Vec2 at = uav.known[uav.route.front()];
  for (size_t k = 1; k < uav.route.size() && uav.route[k - 1] != target; ++k) {
    left += (uav.known[uav.route[k]] - at).norm();
    at = uav.known[uav.route[k]];
  }
  return left;
}

void TeamWorld::synchroniseAttacks(bool report) {
  for (size_t t = 0; t < targets_.size(); ++t) {
    const TeamTarget& target = targets_[t];
    if (!target.present || target.hit || specs_[t].requiredUavs < 2) continue;
    // Every UAV that will attack it: those whose current leg ends there are timed, the others
    // (with targets to attack first, at their own speed) come into the common time with the
    // least way they can have left.
    std::vector<size_t> team;
    std::vector<Approach> approaches;
    std::vector<char> timed;
    for (size_t u = 0; u < uavs_.size(); ++u) {
      const TeamUav& uav = uavs_[u];
      if (!flying(u) ||
          std::find(uav.route.begin(), uav.route.end(), static_cast<int>(t)) == uav.route.end())
        continue;
      const bool current = uav.route.front() == static_cast<int>(t) && uav.activePlanId >= 0;
      team.push_back(u);
      timed.push_back(current);
      approaches.push_back({wayLeft(uav, static_cast<int>(t)),
                            current ? uav.spec.minSpeed : uav.speed,
                            current ? uav.spec.maxSpeed : uav.speed, uav.limits.turnRadius()});
    }
    // Until every UAV it needs is on its way, the ones that are fly at their top speed: the
    // last to come sets the time, and the early ones wait for it where it is cheapest.
    const int need = specs_[t].requiredUavs - static_cast<int>(target.attackedBy.size());
    if (static_cast<int>(team.size()) < need || !target.attackedBy.empty()) {
      for (size_t i = 0; i < team.size(); ++i)
        if (timed[i]) uavs_[team[i]].speed = uavs_[team[i]].spec.maxSpeed;
      continue;
    }
    // Arrivals staggered: UAV i times its arrival as if its way were i steps longer, so that it
    // comes that much ahead of the common time (their ways often end on one approach; staggered,
    // they keep apart). A step is twice the separation, for the drift of the flown ways from the
    // timed ones, where three quarters of the window hold it; else what they hold, down to one
    // separation; else the window is too short to stagger.
    const double sep = scenario_.team.minSeparationKm;
    double slowest = INFINITY;
    for (const Approach& a : approaches) slowest = std::min(slowest, a.minSpeed);
    double window = specs_[t].windowS;
    const double gaps = static_cast<double>(approaches.size() - 1);
    if (gaps > 0.0) {
      const double fits = 0.75 * window * slowest / gaps;
      double step = std::min(2.0 * sep, fits);
      if (step < sep) step = sep * gaps / slowest <= window ? sep : 0.0;
      for (size_t i = 0; i < approaches.size(); ++i)
        approaches[i].lengthKm += static_cast<double>(i) * step;
      window -= step * gaps / slowest;
    }
    // The common time found before is kept while every UAV can still make it.
    Synchronised sync;
    // (Timed afresh when the UAVs on their last leg to it change: a partner that comes onto it
    // has a longer way than the least one it was timed with.)
    int timedCount = 0;
    for (char c : timed) timedCount += c;
    TeamTarget& timing = targets_[t];
    if (timedCount != timing.timedUavs) timing.commonTimeS = NAN;
    timing.timedUavs = timedCount;
    const double kept = timing.commonTimeS - time_;
    if (kept > 0.0) {
      sync.found = true;
      sync.commonS = kept;
      for (size_t i = 0; i < approaches.size() && sync.found; ++i) {
        const auto timing = timingFor(approaches[i], kept, timed[i] ? window : kept);
        sync.found = timing.has_value();
        if (timing) sync.uavs.push_back(*timing);
      }
    }
    if (!sync.found && kept > 0.0) ++timing.timingBreaks;
    if (timing.timingBreaks > kMaxTimingBreaks) {
      // The flown ways keep drifting from the timed ones (UAVs of one speed, whose circles
      // are the only correction): they fly at their top speed, and the first to come waits
      // at the target for the others (detectAttacks).
      for (size_t i = 0; i < team.size(); ++i) {
        if (!timed[i]) continue;
        uavs_[team[i]].speed = uavs_[team[i]].spec.maxSpeed;
        uavs_[team[i]].holdingCircles = 0;
      }
      continue;
    }
    if (!sync.found) sync = synchroniseArrivals(approaches, window);
    timing.commonTimeS = sync.found ? time_ + sync.commonS : NAN;
    if (!sync.found) {
      if (report)
        recording_.events.push_back(
            {time_, "the attack on " + specs_[t].id + " cannot be timed: " + sync.reason});
      continue;
    }
    for (size_t i = 0; i < team.size(); ++i) {
      if (!timed[i]) continue;
      TeamUav& uav = uavs_[team[i]];
      // A place chosen earlier and still ahead is kept: the circles are flown where planned.
      const bool placed = uav.holdingCircles > 0 && uav.holdingAtKm >= uav.follower.progress();
      uav.speed = sync.uavs[i].speed;
      uav.holdingCircles = sync.uavs[i].holdingCircles;
      if (placed && uav.holdingCircles > 0) continue;
      uav.holdingAtKm = -1.0;
      if (uav.holdingCircles > 0) {
        const planner::Polyline rest = remainingPath(uav.follower.path(), uav.follower.progress());
        // Where the others' ways keep clear of its circle, if the path has such a place.
        const double r = uav.limits.turnRadius();
        const std::vector<std::vector<Vec2>> ways = predictedWays();
        auto clear = [&](const Vec2& centre) { return clearOfOtherWays(team[i], centre, r, ways); };
        auto place = cheapestHoldingPlace(*planner_, rest, r, 10.0, clear);
        if (!place) place = cheapestHoldingPlace(*planner_, rest, r);
        if (place) {
          uav.holdingAtKm = uav.follower.progress() + place->alongKm;
          uav.holdingSide = place->side;
        } else {
          uav.recording.events.push_back({time_, "no safe place for UAV " + uav.spec.id +
                                                     "'s holding circles before " + specs_[t].id +
                                                     ": it slows down only"});
          uav.holdingCircles = 0;
        }
      }
    }
  }
}

void TeamWorld::flyCircle(TeamUav& uav, double distance) {
  // At the turn limit: each sub-step an arc of the holding circle, flown exactly (its chord).
  const double kappa = uav.limits.maxTurnPerKm * uav.holdingSide;
  const double tol = planner_->field().battlefield.tolerance();
  while (distance > 1e-12) {
    const double ds = std::min(uav.limits.subStep, distance);
    const double turn = kappa * ds;
    const double chord =
        std::abs(turn) > 1e-12 ? 2.0 * std::sin(std::abs(turn) / 2.0) / std::abs(kappa) : ds;
    const Vec2 a = uav.flight.position;
    const double h = uav.flight.heading + turn / 2.0;
    const Vec2 b = a + chord * Vec2(std::cos(h), std::sin(h));
    const double margin = planner_->threatIndex().radarMargin(a, b);
    uav.flight.position = b;
    uav.flight.heading = planner::wrapAngle(uav.flight.heading + turn);
    uav.distanceFlown += ds;
    uav.flownCost += planner_->costModel().segment(a, b);
    uav.minRadarMargin = std::min(uav.minRadarMargin, margin);
    uav.maxTurnPerKm = std::max(uav.maxTurnPerKm, std::abs(turn) / ds);
    distance -= ds;
    // What is left of the circle; a rounding residue counts as none, so that it ends.
    if (uav.holdingLeftKm > 0.0)
      uav.holdingLeftKm = uav.holdingLeftKm - ds > 1e-9 ? uav.holdingLeftKm - ds : 0.0;
    uav.fineTrack.push_back({uav.fineTrack.back().timeS + ds / uav.speed, b});
    if (margin < -tol) {
      const size_t u = static_cast<size_t>(&uav - uavs_.data());
      loseUav(u, UavStatus::Destroyed,
              "UAV " + uav.spec.id + " flew into a kill zone while circling at t = " +
                  sim::formatted("%.0f s", time_));
      return;
    }
  }
}

double TeamWorld::flyAlong(size_t u, double distance) {
  TeamUav& uav = uavs_[u];
  const planner::CostModel model = planner_->costModel();
  const double pieceLen = planner_->costPieceLength();
  const planner::ThreatIndex& index = planner_->threatIndex();
  const double tol = planner_->field().battlefield.tolerance();
  bool destroyed = false;
  const double flown = uav.follower.fly(
      uav.flight, distance, uav.limits, index,
      [&](const sim::FlightState& a, const sim::FlightState& b, double turn, double ds) {
        const double margin = index.radarMargin(a.position, b.position);
        uav.distanceFlown += ds;
        planner::CostParts c = model.segment(a.position, b.position);
        c.sam *= ds / pieceLen;
        uav.flownCost += c;
        uav.minRadarMargin = std::min(uav.minRadarMargin, margin);
        if (ds > 1e-9) uav.maxTurnPerKm = std::max(uav.maxTurnPerKm, std::abs(turn) / ds);
        uav.fineTrack.push_back({uav.fineTrack.back().timeS + ds / uav.speed, b.position});
        if (margin < -tol && index.radarMargin(b.position, b.position) < -tol) {
          destroyed = true;
          return false;
        }
        return true;
      });
  if (destroyed)
    loseUav(u, UavStatus::Destroyed,
            "UAV " + uav.spec.id + " flew into a kill zone too close ahead to turn away from at " +
                "t = " + sim::formatted("%.0f s", time_));
  return flown;
}

void TeamWorld::fly(size_t u, double dt) {
  TeamUav& uav = uavs_[u];
  if (!flying(u)) return;
  // Where it was since its last sample (a step it did not fly, when that is older).
  if (uav.fineTrack.back().timeS < time_) uav.fineTrack.push_back({time_, uav.flight.position});
  double distance = uav.speed * dt;
  if (std::isnan(uav.flight.heading)) uav.flight.heading = 0.0;
  // Idle (no target for it now): circle at the turn limit, on the side with more room.
  if (uav.route.empty() || uav.activePlanId < 0) {
    if (uav.movingAside && uav.route.empty()) {
      // To its place aside first (team_world_separation.cpp), then circling there.
      const double flown = flyAlong(u, distance);
      if (!flying(u)) return;
      distance -= flown;
      if (uav.follower.finished() || uav.follower.trouble() != sim::FlightTrouble::None ||
          flown <= 1e-12) {
        uav.movingAside = false;
        uav.idleSide = 0;
      }
      if (distance <= 1e-12) return;
    }
    if (uav.idleSide == 0) uav.idleSide = roomierSide(uav);
    uav.holdingSide = uav.idleSide;
    uav.holdingLeftKm = 0.0;
    flyCircle(uav, distance);
    return;
  }
  uav.idleSide = 0;
  const double circle = 2.0 * std::numbers::pi * uav.limits.turnRadius();
  while (distance > 1e-12 && flying(u)) {
    if (uav.holdingLeftKm <= 0.0 && uav.holdingCircles > 0 &&
        (uav.holdingAtKm < 0.0 || uav.follower.progress() >= uav.holdingAtKm - 1e-9)) {
      --uav.holdingCircles;
      uav.holdingLeftKm = circle;
    }
    if (uav.holdingLeftKm > 0.0) {
      const double piece = std::min(distance, uav.holdingLeftKm);
      flyCircle(uav, piece);
      if (piece <= 1e-12) uav.holdingLeftKm = 0.0;  // too little to fly: the circle is done
      distance -= piece;
      continue;
    }
    // Along the plan, up to the holding place if there is one ahead.
    double piece = distance;
    if (uav.holdingCircles > 0 && uav.holdingAtKm > uav.follower.progress())
      piece =
          std::min(piece, std::max(uav.limits.subStep, uav.holdingAtKm - uav.follower.progress()));
    const double flown = flyAlong(u, piece);
    distance -= piece;
    if (!flying(u)) return;  // destroyed
    if (uav.follower.trouble() != sim::FlightTrouble::None) {
      loseUav(u, UavStatus::Stuck,
              "UAV " + uav.spec.id + " could not follow its path to " +
                  specs_[uav.route.front()].id + " within its turn limit");
      return;
    }
    if (uav.follower.finished() || flown <= 1e-12) {
      // At its path's end short of the target (it moved unseen, or circles took it off its
      // way): a new path from here at the next step; circle meanwhile.
      if (!uav.pendingReplan &&
          (uav.known[uav.route.front()] - uav.flight.position).norm() > uav.spec.hitRadius)
        uav.pendingReplan = ReplanReason::PathEnded;
      if (uav.idleSide == 0) uav.idleSide = roomierSide(uav);
      uav.holdingSide = uav.idleSide;
      flyCircle(uav, distance);
      return;
    }
  }
}

void TeamWorld::detectAttacks(size_t u) {
  TeamUav& uav = uavs_[u];
  if (!flying(u) || uav.route.empty()) return;
  const int ti = uav.route.front();
  TeamTarget& t = targets_[ti];
  if ((t.position - uav.flight.position).norm() > uav.spec.hitRadius) return;
  if (specs_[ti].requiredUavs > 1 && t.attackedBy.empty() && !partnersWithinWindow(u, ti)) {
    // The first to come strikes only when the others can follow within the window: until
    // then it circles where it is (within its hit radius).
    if (uav.holdingLeftKm <= 0.0 && uav.holdingCircles == 0) {
      uav.holdingCircles = 1;
      uav.holdingAtKm = -1.0;
    }
    return;
  }
  t.attackedBy.push_back(static_cast<int>(u));
  t.attackTimes.push_back(time_);
  uav.recording.hits.push_back({ti, time_, uav.flight.position});
  uav.route.erase(uav.route.begin());
  uav.legStarted = false;
  uav.activePlanId = uav.route.empty() ? -1 : uav.activePlanId;
  uav.holdingCircles = 0;
  uav.holdingLeftKm = 0.0;
  uav.speed = uav.spec.speed;
  if (!uav.route.empty()) {
    uav.pendingReplan = ReplanReason::TargetHit;
  } else {
    leaveIfNothingLeft(uav);
  }
  if (static_cast<int>(t.attackedBy.size()) < specs_[ti].requiredUavs) return;
  t.hit = true;
  t.hitTime = time_;
  AttackRecord a;
  a.target = ti;
  a.uavs = t.attackedBy;
  a.arrivalsS = t.attackTimes;
  a.spreadS = t.attackTimes.back() - t.attackTimes.front();
  a.withinWindow = a.spreadS <= specs_[ti].windowS + 1e-9;
  a.timeS = time_;
  recording_.attacks.push_back(a);
  for (TeamUav& other : uavs_) {  // a UAV still on its way to it turns to its next target
    auto it = std::find(other.route.begin(), other.route.end(), ti);
    if (it == other.route.end()) continue;
    const bool front = it == other.route.begin();
    other.route.erase(it);
    if (front) {
      other.legStarted = false;
      other.holdingCircles = 0;
      if (other.route.empty())
        other.activePlanId = -1;
      else
        other.pendingReplan = ReplanReason::TargetHit;
    }
  }
  requestAllocation(specs_[ti].id + " hit");
}

bool TeamWorld::partnersWithinWindow(size_t u, int target) const {
  const int need = specs_[target].requiredUavs - 1;
  int partners = 0;
  double latest = 0.0;
  for (size_t o = 0; o < uavs_.size(); ++o) {
    const TeamUav& other = uavs_[o];
    if (o == u || !flying(o) ||
        std::find(other.route.begin(), other.route.end(), target) == other.route.end())
      continue;
    ++partners;
    const bool current = other.route.front() == target;
    latest = std::max(latest, wayLeft(other, target) /
                                  (current ? other.spec.maxSpeed : std::max(other.speed, 1e-9)));
  }
  // No partner on its way (none can reach it): waiting would not bring one.
  return partners < need || latest <= specs_[target].windowS;
}

void TeamWorld::record() {
  for (size_t u = 0; u < uavs_.size(); ++u) {
    TeamUav& uav = uavs_[u];
    if (!flying(u)) {
      if (uav.lastSampleWritten) continue;  // out of the air: its last sample stands
      uav.lastSampleWritten = true;
    }
    const int target = uav.route.empty() ? -1 : uav.route.front();
    uav.recording.track.push_back(
        {time_, uav.flight.position, uav.flight.heading, target, uav.activePlanId});
  }
  recording_.stateHashes.push_back(stateHash());
}

void TeamWorld::checkEnd() {
  bool eventsLeft = nextEvent_ < scenario_.events.size();
  bool anyFlying = false, anyWork = false, allHit = true;
  for (size_t u = 0; u < uavs_.size(); ++u) {
    if (!flying(u)) continue;
    anyFlying = true;
    anyWork = anyWork || !uavs_[u].route.empty();
  }
  for (const TeamTarget& t : targets_) allHit = allHit && t.hit;
  if (allHit && !targetsToCome()) {
    finish(TeamOutcome::AllTargetsHit, "all targets hit");
  } else if (!anyFlying) {
    finish(TeamOutcome::TeamLost, "no UAV of the team is left");
  } else if (!anyWork && !pendingAllocation_ && !eventsLeft) {
    std::string left;
    for (size_t i = 0; i < targets_.size(); ++i)
      if (!targets_[i].hit) left += (left.empty() ? "" : ", ") + specs_[i].id;
    finish(TeamOutcome::TargetsUnreachable, "no UAV left can reach " + left);
  } else if (time_ >= scenario_.sim.timeLimit - 1e-9) {
    finish(TeamOutcome::TimeLimit,
           "the time limit of " + std::to_string(scenario_.sim.timeLimit) + " s was reached");
  }
}

bool TeamWorld::leaveIfNothingLeft(TeamUav& uav) {
  // Nothing left for it: every target of the last allocation given to a UAV, none to come.
  if (!recording_.allocations.empty() && !recording_.allocations.back().unassigned.empty())
    return false;
  if (targetsToCome()) return false;
  uav.status = UavStatus::Done;
  uav.statusReason =
      "nothing left to attack: it left the field at t = " + sim::formatted("%.0f s", time_);
  uav.recording.events.push_back({time_, uav.statusReason});
  uav.activePlanId = -1;
  return true;
}

bool TeamWorld::targetsToCome() const {
  return nextEvent_ < eventsBeforeLastTarget_;
}

void TeamWorld::finish(TeamOutcome o, std::string reason) {
  outcome_ = o;
  recording_.outcomeReason = std::move(reason);
}

// The team's separation (docs/teams.md, "Separation"): by timing first (holding circles), then
// by a change of way (a UAV with nothing to attack moves aside; one on its way steps aside of its
// plan), every step over the ways predicted two minutes ahead. What nothing resolves is recorded;
// the flown tracks are checked afterwards (TeamWorld::separation), never assumed.

void TeamWorld::separateByTiming() {
  // Once, when the UAVs have their first plans: the later UAVs in the team's order wait
  // (holding circles where they are) until their way keeps clear of the earlier ones'.
  const double minSep = scenario_.team.minSeparationKm;
  if (minSep <= 0.0) return;
  std::vector<size_t> who;
  std::vector<PlannedFlight> flights;
  for (size_t u = 0; u < uavs_.size(); ++u) {
    const TeamUav& uav = uavs_[u];
    if (!flying(u) || uav.activePlanId < 0) continue;
    if (uav.holdingCircles > 0) continue;  // timed for a simultaneous attack
    who.push_back(u);
    flights.push_back({uav.follower.path(), uav.speed, 0.0});
  }
  if (flights.size() < 2) return;
  const TimingResolution timing = deconflictByTiming(flights, minSep);
  for (size_t i = 0; i < who.size(); ++i) {
    TeamUav& uav = uavs_[who[i]];
    if (timing.delaysS[i] <= 0.0) continue;
    const double circle = 2.0 * std::numbers::pi * uav.limits.turnRadius();
    uav.holdingCircles = static_cast<int>(std::ceil(timing.delaysS[i] * uav.speed / circle));
    uav.holdingAtKm = -1.0;
    uav.recording.events.push_back({time_, "UAV " + uav.spec.id + " waits " +
                                               sim::formatted("%.0f s", timing.delaysS[i]) +
                                               " (holding circles) to keep its separation"});
  }
  for (size_t i : timing.unresolved) {
    recording_.events.push_back(
        {time_, "UAV " + uavs_[who[i]].spec.id +
                    ": no wait keeps its predicted track clear of the UAVs before it"});
  }
}

int TeamWorld::roomierSide(const TeamUav& uav) const {
  const double r = uav.limits.turnRadius();
  const Vec2 p = uav.flight.position;
  const double h = uav.flight.heading;
  const planner::Rect& b = scenario_.threats.battlefield;
  int best = 1;
  double bestRoom = -INFINITY;
  for (int side : {1, -1}) {
    const Vec2 c = p + side * r * Vec2(-std::sin(h), std::cos(h));
    const double border =
        std::min({c.x() - b.min.x(), b.max.x() - c.x(), c.y() - b.min.y(), b.max.y() - c.y()}) - r;
    const double room = std::min(border, planner_->threatIndex().radarMargin(c, c) - r);
    if (room > bestRoom) {
      bestRoom = room;
      best = side;
    }
  }
  return best;
}

std::vector<Vec2> TeamWorld::predictedPositions(const TeamUav& uav, double delayS,
                                                const planner::Polyline* path) const {
  // Where it will be every kPredictStepS up to kPredictHorizonS: circling (its circle's
  // centre, within one turn radius of where it is) for its wait, then along what is left of
  // its plan (or its way aside, or the path given) at its speed, circling again where its
  // holding circles ahead are placed.
  std::vector<Vec2> out;
  const bool onPlan = !uav.route.empty() && uav.activePlanId >= 0;
  const bool aside = uav.route.empty() && uav.movingAside;
  const bool moving = onPlan || aside || path != nullptr;
  const planner::Polyline& way = path != nullptr ? *path : uav.follower.path();
  const double from = path != nullptr ? 0.0 : uav.follower.progress();
  const double circlesS =
      uav.holdingCircles * 2.0 * std::numbers::pi * uav.limits.turnRadius() / uav.speed;
  double wait = delayS + uav.holdingLeftKm / uav.speed;
  double holdAheadKm = -1.0;  // where along the way the circles ahead start
  if (uav.holdingCircles > 0 && uav.holdingAtKm < 0.0) wait += circlesS;
  if (uav.holdingCircles > 0 && uav.holdingAtKm >= from && path == nullptr)
    holdAheadKm = uav.holdingAtKm - from;
  for (double t = 0.0; t <= kPredictHorizonS; t += kPredictStepS) {
    if (!moving || t < wait) {
      out.push_back(uav.flight.position);
      continue;
    }
    double along = (t - wait) * uav.speed;
    if (holdAheadKm >= 0.0 && along > holdAheadKm)
      along = std::max(holdAheadKm, along - circlesS * uav.speed);
    out.push_back(pointAlong(way, from + along));
  }
  return out;
}

void TeamWorld::keepApart() {
  // Where two UAVs' predicted ways come closer than the separation (with room for a holding
  // circle): a UAV with nothing to attack moves aside; else one of them flies a holding circle
  // now, the later one in the team's order if that keeps them apart, else the earlier one (a
  // UAV timed for a simultaneous attack is not held); else one steps aside of its plan, one not
  // timed first. Where none of it does, the conflict is recorded.
  const double minSep = scenario_.team.minSeparationKm;
  if (minSep <= 0.0) return;
  const size_t n = uavs_.size();
  if (conflictReportedS_.size() != n * n) conflictReportedS_.assign(n * n, -INFINITY);
  std::vector<std::vector<Vec2>> ways = predictedWays();
  auto timed = [&](size_t u) {
    const TeamUav& h = uavs_[u];
    return !h.route.empty() && specs_[h.route.front()].requiredUavs > 1;
  };
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j) {
      if (!flying(i) || !flying(j)) continue;
      const double room =
          minSep + 2.0 * std::max(uavs_[i].limits.turnRadius(), uavs_[j].limits.turnRadius());
      if (closestOf(ways[i], ways[j]) >= room) continue;
      bool resolved = false;
      for (size_t idle : {j, i}) {
        if (resolved || !uavs_[idle].route.empty() || !moveAside(idle, ways, room)) continue;
        ways[idle] = predictedPositions(uavs_[idle], 0.0);
        resolved = closestOf(ways[i], ways[j]) >= room;
      }
      for (size_t held : {j, i}) {
        if (resolved) break;
        TeamUav& h = uavs_[held];
        if (timed(held) || h.route.empty() || h.holdingLeftKm > 0.0) continue;
        const double circleS = 2.0 * std::numbers::pi * h.limits.turnRadius() / h.speed;
        const std::vector<Vec2> waited = predictedPositions(h, circleS);
        const std::vector<Vec2>& other = ways[held == i ? j : i];
        const double now = (ways[i].front() - ways[j].front()).norm();
        const double after = closestOf(waited, other);
        if (after >= room || (now < room && after >= now && after > closestOf(ways[held], other))) {
          h.holdingCircles = std::max(h.holdingCircles, 0) + 1;
          h.holdingAtKm = -1.0;
          ways[held] = waited;
          resolved = true;
        }
      }
      // A UAV timed for a simultaneous attack keeps its approach: it steps aside only where it
      // is back on its way well before the target (its timing is set again every step).
      const bool jFirst = !timed(j) || timed(i);
      for (size_t stepper : {jFirst ? j : i, jFirst ? i : j}) {
        if (resolved || !sidestep(stepper, ways, room, timed(stepper))) continue;
        ways[stepper] = predictedPositions(uavs_[stepper], 0.0);
        resolved = closestOf(ways[i], ways[j]) >= room;
      }
      double& reported = conflictReportedS_[i * n + j];
      if (!resolved && time_ - reported >= kConflictReportEveryS) {
        reported = time_;
        recording_.events.push_back(
            {time_, "UAVs " + uavs_[i].spec.id + " and " + uavs_[j].spec.id +
                        " are predicted within " +
                        sim::formatted("%.1f km", closestOf(ways[i], ways[j])) +
                        " of each other in the next 120 s: no wait, place aside or step aside "
                        "keeps them apart"});
      }
    }
  }
}

std::vector<std::vector<Vec2>> TeamWorld::predictedWays() const {
  std::vector<std::vector<Vec2>> ways(uavs_.size());
  for (size_t u = 0; u < uavs_.size(); ++u)
    if (flying(u)) ways[u] = predictedPositions(uavs_[u], 0.0);
  return ways;
}

bool TeamWorld::clearOfOtherWays(size_t u, const Vec2& centre, double radiusKm,
                                 const std::vector<std::vector<Vec2>>& ways) const {
  const double minSep = scenario_.team.minSeparationKm;
  if (minSep <= 0.0) return true;
  for (size_t o = 0; o < uavs_.size(); ++o) {
    if (o == u || !flying(o)) continue;
    const double reach = minSep + radiusKm + 2.0 * uavs_[o].limits.turnRadius();
    for (const Vec2& p : ways[o])
      if ((p - centre).norm() < reach) return false;
  }
  return true;
}

bool TeamWorld::moveAside(size_t u, const std::vector<std::vector<Vec2>>& ways, double roomKm) {
  // The nearest place, least turn first, whose straight way there and circle keep clear of the
  // kill zones and the borders and whose predicted way keeps roomKm plus a turn radius from
  // every other UAV's; else the place that keeps farthest, when that is better than staying.
  TeamUav& uav = uavs_[u];
  if (time_ - uav.lastSidestepS < kSidestepEveryS) return false;
  const double r = uav.limits.turnRadius();
  const planner::Rect& b = scenario_.threats.battlefield;
  const planner::ThreatIndex& index = planner_->threatIndex();
  // From the next sample on: where it is now is the same for every place, and it may be too
  // close already (two UAVs circling side by side).
  auto clearOfOthers = [&](const std::vector<Vec2>& mine) {
    double d = INFINITY;
    for (size_t o = 0; o < uavs_.size(); ++o)
      if (o != u && flying(o)) d = std::min(d, closestOf(mine, ways[o], 1));
    return d;
  };
  const double reach = roomKm + 2.0 * r;
  double best = clearOfOthers(ways[u]) + 1e-6;
  std::optional<Vec2> place;
  const Vec2 p = uav.flight.position;
  for (const Vec2& c : asidePlaces(p, uav.flight.heading, {reach, 2.0 * reach, 4.0 * reach}, 16)) {
    if (!b.contains(c, -2.0 * r)) continue;  // its circle 2 turn radii inside the borders
    if (index.radarMargin(c, c) < 2.0 * r || index.radarMargin(p, c) < r) continue;
    const planner::Polyline way{p, c};
    const double clear = clearOfOthers(predictedPositions(uav, 0.0, &way));
    if (clear > best) {
      best = clear;
      place = c;
      if (clear >= roomKm + r) break;
    }
  }
  if (!place) return false;
  uav.follower = sim::PathFollower(planner::Polyline{p, *place});
  uav.movingAside = true;
  uav.idleSide = 0;
  uav.lastSidestepS = time_;
  uav.recording.events.push_back({time_, "UAV " + uav.spec.id + " moves aside to (" +
                                             sim::formatted("%.1f", place->x()) + ", " +
                                             sim::formatted("%.1f", place->y()) +
                                             ") km to keep clear of the others' ways"});
  return true;
}

bool TeamWorld::sidestep(size_t u, const std::vector<std::vector<Vec2>>& ways, double roomKm,
                         bool keepApproach) {
  TeamUav& uav = uavs_[u];
  if (uav.route.empty() || uav.activePlanId < 0 || uav.pendingReplan || uav.holdingLeftKm > 0.0 ||
      uav.holdingCircles > 0 || time_ - uav.lastSidestepS < kSidestepEveryS)
    return false;
  // Its closest predicted approach to another UAV: where, and to whom.
  size_t other = uavs_.size(), at = 0;
  double closest = INFINITY;
  for (size_t o = 0; o < uavs_.size(); ++o) {
    if (o == u || !flying(o)) continue;
    for (size_t k = 0; k < ways[u].size() && k < ways[o].size(); ++k) {
      const double d = (ways[u][k] - ways[o][k]).norm();
      if (d < closest) {
        closest = d;
        other = o;
        at = k;
      }
    }
  }
  if (other == uavs_.size() || closest >= roomKm) return false;
  const planner::Polyline& path = uav.follower.path();
  const double atKm = std::min(uav.follower.progress() + at * kPredictStepS * uav.speed,
                               planner::polylineLength(path));
  const Vec2 d = directionAlong(path, atKm);
  const int away = (ways[u][at] - ways[other][at]).dot(Vec2(-d.y(), d.x())) >= 0.0 ? 1 : -1;
  const sim::Replan& active = uav.recording.replans[uav.activePlanId];
  const double r = uav.limits.turnRadius();
  const planner::CostModel model = planner_->costModel();
  const double pieceLen = planner_->costPieceLength();
  const double length = planner::polylineLength(path);
  for (int side : {away, -away}) {
    for (double offset : {roomKm, 2.0 * roomKm}) {
      if (keepApproach && atKm + 2.0 * offset > length - uav.spec.hitRadius - roomKm) continue;
      planner::Plan plan;
      plan.method = active.plan.method;
      plan.k = active.plan.k;
      planner::PlanPart part;
      part.kind = planner::PlanPart::Kind::Path;
      part.points =
          sidestepPath(path, uav.flight.position, uav.follower.progress(), atKm, side, offset);
      part.cost = planner::fineCost(model, part.points, pieceLen);
      plan.parts.push_back(std::move(part));
      planner::finishPlan(planner_->field(), plan, &planner_->threatIndex());
      // Clear of the kill zones by a turn radius (the turns aside are flown at the limit), or
      // as clear as the plan it replaces.
      if (!plan.found() || plan.minRadarMargin < std::min(r, active.plan.minRadarMargin)) continue;
      const std::vector<Vec2> mine = predictedPositions(uav, 0.0, &plan.path);
      // Clear of the other by the room, or, when they are closer than that already, never
      // closer than now and farther than before at their closest; no worse for the rest.
      bool clear = true;
      for (size_t o = 0; o < uavs_.size() && clear; ++o) {
        if (o == u || !flying(o)) continue;
        const double before = closestOf(ways[u], ways[o]);
        const double after = closestOf(mine, ways[o]);
        if (o == other) {
          const double now = (ways[u].front() - ways[o].front()).norm();
          clear = after >= std::min(roomKm, now) && after > before;
        } else {
          clear = after >= std::min(roomKm, before);
        }
      }
      if (!clear) continue;
      planner::addFineCost(model, pieceLen, plan);
      sim::Replan step;
      step.id = static_cast<int>(uav.recording.replans.size());
      step.time = time_;
      step.reason = sim::ReplanReason::Separation;
      step.target = active.target;
      step.initialOfLeg = false;
      step.from = uav.flight.position;
      step.goal = active.goal;
      step.plan = std::move(plan);
      uav.recording.replans.push_back(std::move(step));
      const sim::Replan& made = uav.recording.replans.back();
      uav.activePlanId = made.id;
      uav.follower = sim::PathFollower(made.plan.path);
      uav.lastSidestepS = time_;
      uav.recording.events.push_back(
          {time_, "UAV " + uav.spec.id + " steps " + sim::formatted("%.1f km", offset) +
                      " aside of its plan to keep clear of UAV " + uavs_[other].spec.id});
      return true;
    }
  }
  return false;
}

SeparationReport TeamWorld::separation() const {
  std::vector<TimedTrack> tracks;
  for (const TeamUav& u : uavs_) tracks.push_back(u.fineTrack);
  return checkSeparation(tracks, scenario_.team.minSeparationKm);
}

uint64_t TeamWorld::stateHash() const {
  sim::StateHash f;
  f.num(time_);
  for (const TeamUav& u : uavs_) {
    f.num(u.flight.position.x());
    f.num(u.flight.position.y());
    f.num(u.flight.heading);
    f.num(static_cast<int64_t>(u.status));
    f.num(static_cast<int64_t>(u.activePlanId));
    f.num(static_cast<int64_t>(u.route.empty() ? -1 : u.route.front()));
  }
  f.num(static_cast<int64_t>(outcome_));
  for (const TeamTarget& t : targets_) {
    f.num(t.position.x());
    f.num(t.position.y());
    f.num(static_cast<int64_t>(t.hit));
  }
  return f.h;
}

}  // namespace uav::team

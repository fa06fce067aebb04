#include "planner/methods/paper/apf.h"

#include <cmath>
#include <limits>

namespace uav::planner {

std::string_view toString(ApfStatus s) {
  switch (s) {
    case ApfStatus::Reached:
      return "reached";
    case ApfStatus::LocalMinimum:
      return "local_minimum";
    case ApfStatus::EnteredKillZone:
      return "entered_kill_zone";
    case ApfStatus::StepLimit:
      return "step_limit";
  }
  return "unknown";
}

namespace {

/// The goal distance's powers, rho_g^n and rho_g^(n - 1), of one step: the same for every
/// obstacle, so computed once a step rather than twice an obstacle (the pow calls were a
/// quarter of a replan at 1,000 radars).
class GoalPowers {
 public:
  GoalPowers(double rhoG, double n) : rhoG_(rhoG), exponent_(n) {}
  double n() { return ready(), n_; }              ///< rho_g^n
  double nMinus1() { return ready(), nMinus1_; }  ///< rho_g^(n - 1)

 private:
  void ready() {  // on the first obstacle near: a step with none pays no pow
    if (done_) return;
    n_ = std::pow(rhoG_, exponent_);
    nMinus1_ = std::pow(rhoG_, exponent_ - 1);
    done_ = true;
  }
  double rhoG_, exponent_;
  double n_ = 0.0, nMinus1_ = 0.0;
  bool done_ = false;
};

/// Adds the improved repulsion of one obstacle whose edge is at distance rho from p, and lowers
/// `clearance` to that distance where it is within rho0.
void addRepulsion(const ApfParams& prm, const Vec2& p, const Vec2& centre, double edgeRadius,
                  const Vec2& toGoalUnit, GoalPowers& rhoG, Vec2& force, double& clearance) {
  const Vec2 away = p - centre;
  // Far beyond rho0 of the edge, by more than any rounding: the test below would return too.
  // (Most threats a step is handed are; this spares their square root.)
  const double far = prm.rho0 + edgeRadius;
  if (away.squaredNorm() > far * far * (1.0 + 1e-12)) return;
  const double dc = away.norm();
  clearance = std::min(clearance, dc - edgeRadius);
  const double rho = std::max(dc - edgeRadius, 1e-6);
  if (rho > prm.rho0 || dc <= 0.0) return;
  const double inv = 1.0 / rho - 1.0 / prm.rho0;
  const double f1 = prm.eta * inv * rhoG.n() / (rho * rho);              // (8)
  const double f2 = 0.5 * prm.n * prm.eta * inv * inv * rhoG.nMinus1();  // (9)
  force += f1 * (away / dc) + f2 * toGoalUnit;
}

/// apfForce, and the least distance from p to a threat's edge within rho0 of it (+infinity when
/// none is; -infinity when p is the goal, where no force is summed).
Vec2 forceAt(const ThreatIndex& index, const ApfParams& prm, const Vec2& p, const Vec2& goal,
             double& clearance) {
  clearance = -INFINITY;
  const Vec2 toGoal = goal - p;
  const double rhoG = toGoal.norm();
  if (rhoG <= 0.0) return Vec2::Zero();
  clearance = INFINITY;
  const Vec2 toGoalUnit = toGoal / rhoG;
  Vec2 force = prm.xi * toGoal;  // -grad of (6): xi * rho_g towards the goal
  GoalPowers powers(rhoG, prm.n);
  index.forThreatEdgesNear(p, [&](const Vec2& centre, double edge) {
    addRepulsion(prm, p, centre, edge, toGoalUnit, powers, force, clearance);
  });
  return force;
}

}  // namespace

Vec2 apfForce(const ThreatIndex& index, const ApfParams& prm, const Vec2& p, const Vec2& goal) {
  double clearance = 0.0;
  return forceAt(index, prm, p, goal, clearance);
}

Vec2 apfForce(const ThreatField& field, const ApfParams& prm, const Vec2& p, const Vec2& goal) {
  return apfForce(ThreatIndex(field, prm.rho0), prm, p, goal);
}

ApfResult runApf(const ThreatField& field, const ApfParams& prm, const Vec2& start,
                 const Vec2& goal, double initialHeading) {
  return runApf(ThreatIndex(field, prm.rho0), prm, start, goal, initialHeading);
}

ApfResult runApf(const ThreatIndex& index, const ApfParams& prm, const Vec2& start,
                 const Vec2& goal, double initialHeading) {
  ApfResult res;
  res.path.push_back(start);
  Vec2 p = start;
  double heading = initialHeading;
  double best = (goal - start).norm();
  size_t bestStep = 0;

  for (size_t step = 1; step <= prm.maxSteps; ++step) {
    const Vec2 toGoal = goal - p;
    const double rhoG = toGoal.norm();
    if (rhoG == 0.0) {
      res.status = ApfStatus::Reached;
      return res;
    }
    // Near the goal, fly straight onto it when the turn allows; otherwise keep following the
    // field (a goal abeam at close range needs a wider turn first). The goal's bearing only
    // matters near it (an atan2 a step was a tenth of a replan).
    const bool near = rhoG <= std::max(prm.goalTolerance, prm.step);
    const double direct = near ? std::atan2(toGoal.y(), toGoal.x()) : 0.0;
    const bool canFinish =
        near && (std::isnan(heading) || std::abs(wrapAngle(direct - heading)) <= prm.maxTurn);
    double want = direct;
    double clearance = -INFINITY;  // unknown: the step's kill-zone check is made
    if (!canFinish) {
      const Vec2 f = forceAt(index, prm, p, goal, clearance);
      want = std::atan2(f.y(), f.x());
    }
    if (std::isnan(heading)) {
      heading = want;
    } else {
      const double turn = std::clamp(wrapAngle(want - heading), -prm.maxTurn, prm.maxTurn);
      res.maxTurn = std::max(res.maxTurn, std::abs(turn));
      heading = wrapAngle(heading + turn);
    }
    const Vec2 next =
        canFinish ? goal : Vec2(p + prm.step * Vec2(std::cos(heading), std::sin(heading)));
    // A step from p, prm.step long, keeps clear of every kill circle farther from p than that,
    // by more than any rounding: of the radars within rho0, which the force measured, and of
    // the others, farther still. Only a step nearer a circle is checked (most steps are not).
    constexpr double kRounding = 1e-6;  // km; the distances' rounding is far below it
    const bool clear = clearance - prm.step > kRounding && prm.rho0 - prm.step > kRounding;
    if (!clear && index.lethal(p, next)) {
      res.status = ApfStatus::EnteredKillZone;
      return res;
    }
    p = next;
    res.path.push_back(p);
    if (canFinish) {
      res.status = ApfStatus::Reached;
      return res;
    }
    const double d = (goal - p).norm();
    if (d < best - 1e-9) {
      best = d;
      bestStep = step;
    } else if (step - bestStep >= prm.stallWindow) {
      res.status = ApfStatus::LocalMinimum;
      return res;
    }
  }
  res.status = ApfStatus::StepLimit;
  return res;
}

}  // namespace uav::planner

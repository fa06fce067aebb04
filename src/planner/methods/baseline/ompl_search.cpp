#include "planner/methods/baseline/ompl_search.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <memory>
#include <mutex>

#include "planner/fine_cost.h"
#include "planner/threat_index.h"

namespace uav::planner {
namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace {

Vec2 toVec(const ob::State* s) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  return {r->values[0], r->values[1]};
}

/// Exact motion check: the segment keeps outside every kill zone (ThreatIndex::lethal, the same
/// answer as the distance to every radar).
class KillZoneMotionValidator : public ob::MotionValidator {
 public:
  KillZoneMotionValidator(const ob::SpaceInformationPtr& si, const ThreatField& field)
      : ob::MotionValidator(si), field_(field), index_(field, 0.0) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = si_->isValid(s2) && !index_.lethal(toVec(s1), toVec(s2));
    ok ? ++valid_ : ++invalid_;
    return ok;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& lastValid) const override {
    if (checkMotion(s1, s2)) return true;
    // First parameter t in [0, 1] where the segment enters a kill circle; step back 1 m.
    const Vec2 a = toVec(s1), d = toVec(s2) - a;
    const double len = d.norm();
    double tEnter = 1.0;
    for (const Radar& r : field_.radars) {
      if (!(r.killRadius > 0.0)) continue;  // no kill zone (killMargin)
      const Vec2 f = a - r.position;
      const double A = d.squaredNorm(), B = 2.0 * f.dot(d),
                   C = f.squaredNorm() - r.killRadius * r.killRadius;
      if (C <= 0.0) {
        tEnter = 0.0;
        break;
      }
      const double disc = B * B - 4.0 * A * C;
      if (A <= 0.0 || disc < 0.0) continue;
      const double t = (-B - std::sqrt(disc)) / (2.0 * A);
      if (t >= 0.0 && t <= 1.0) tEnter = std::min(tEnter, t);
    }
    const double t = len > 0.0 ? std::max(0.0, tEnter - 1e-3 / len) : 0.0;
    if (lastValid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, t, lastValid.first);
    lastValid.second = t;
    return false;
  }

 private:
  const ThreatField& field_;
  ThreatIndex index_;
};

/// A uniform sampler drawing from its own RNG with a fixed seed, not from OMPL's global stream.
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, uint32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

/// RRT* whose own RNG (the goal bias) is seeded too.
class SeededRRTstar : public og::RRTstar {
 public:
  SeededRRTstar(const ob::SpaceInformationPtr& si, uint32_t seed) : og::RRTstar(si) {
    rng_.setLocalSeed(seed ^ 0x9e3779b9u);
  }
};

/// The paper's J of a motion, with the SAM term scaled by length as for the grid.
class PaperObjective : public ob::OptimizationObjective {
 public:
  PaperObjective(const ob::SpaceInformationPtr& si, const ThreatField& field, double k,
                 double samPieceKm)
      : ob::OptimizationObjective(si), field_(field), k_(k), samPiece_(samPieceKm) {
    description_ = "paper J (fuel, radar, length-scaled SAM)";
    setCostThreshold(ob::Cost(0.0));  // never satisfied: anytime planners use the whole budget
    const double w = 1.0 - k;
    setCostToGoHeuristic([w](const ob::State* s, const ob::Goal* g) {
      return ob::Cost(w * std::max(0.0, g->as<ob::GoalRegion>()->distanceGoal(s)));
    });
  }
  ob::Cost stateCost(const ob::State*) const override { return identityCost(); }
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override {
    return ob::Cost(moveCost(field_, toVec(s1), toVec(s2), samPiece_).weighted(k_));
  }
  ob::Cost motionCostHeuristic(const ob::State* s1, const ob::State* s2) const override {
    return ob::Cost((1.0 - k_) * (toVec(s2) - toVec(s1)).norm());
  }

 private:
  const ThreatField& field_;
  double k_, samPiece_;
};

}  // namespace

const char* toString(OmplAlgorithm a) {
  switch (a) {
    case OmplAlgorithm::RRTstar:
      return "RRTstar";
    case OmplAlgorithm::PRMstar:
      return "PRMstar";
    case OmplAlgorithm::BITstar:
      return "BITstar";
  }
  return "?";
}

void initOmpl(std::uint32_t seed) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(seed);
}

namespace {
/// OMPL's console quiet once per process (it prints a line per solve at its default level).
void quietOmpl() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); });
}
}  // namespace

OmplResult planOmpl(const ThreatField& field, const Vec2& start, const Vec2& goal, double k,
                    const OmplOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  OmplResult r;
  quietOmpl();
  const bool seeded = options.iterations > 0;

  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, field.battlefield.min.x());
  bounds.setHigh(0, field.battlefield.max.x());
  bounds.setLow(1, field.battlefield.min.y());
  bounds.setHigh(1, field.battlefield.max.y());
  space->setBounds(bounds);
  if (seeded) {
    const uint32_t seed = options.seed;
    space->setStateSamplerAllocator([seed](const ob::StateSpace* sp) -> ob::StateSamplerPtr {
      return std::make_shared<SeededSampler>(sp, seed);
    });
  }

  og::SimpleSetup ss(space);
  const ob::SpaceInformationPtr si = ss.getSpaceInformation();
  ob::SpaceInformation* siRaw = si.get();
  ss.setStateValidityChecker([&field, siRaw](const ob::State* s) {
    return siRaw->satisfiesBounds(s) && field.radarMargin(toVec(s)) > 0.0;
  });
  si->setMotionValidator(std::make_shared<KillZoneMotionValidator>(si, field));

  ob::ScopedState<> a(space), b(space);
  a[0] = start.x();
  a[1] = start.y();
  b[0] = goal.x();
  b[1] = goal.y();
  ss.setStartAndGoalStates(a, b);
  ss.setOptimizationObjective(std::make_shared<PaperObjective>(si, field, k, options.samPieceKm));

  switch (options.algorithm) {
    case OmplAlgorithm::RRTstar: {
      auto rrt = seeded ? std::make_shared<SeededRRTstar>(si, options.seed)
                        : std::make_shared<og::RRTstar>(si);
      if (options.rangeKm > 0.0) rrt->setRange(options.rangeKm);
      ss.setPlanner(rrt);
      break;
    }
    case OmplAlgorithm::PRMstar:
      ss.setPlanner(std::make_shared<og::PRMstar>(si));
      break;
    case OmplAlgorithm::BITstar:
      ss.setPlanner(std::make_shared<og::BITstar>(si, "kBITstar"));
      break;
  }
  ss.setup();

  Clock::time_point solveStart;
  bool first = true;
  ss.getProblemDefinition()->setIntermediateSolutionCallback(
      [&](const ob::Planner*, const std::vector<const ob::State*>& states, const ob::Cost cost) {
        const double t = std::chrono::duration<double>(Clock::now() - solveStart).count();
        if (first) {
          r.firstSolution = t;
          r.firstTotal = cost.value();
        }
        first = false;
        if (options.recordImprovements) {
          // OMPL reports the states from the goal back to the start; RRT* leaves out both ends,
          // BIT* keeps them: the path is rebuilt from start to goal either way.
          Polyline path{start};
          for (auto it = states.rbegin(); it != states.rend(); ++it) {
            const Vec2 p = toVec(*it);
            if (p != path.back() && p != goal) path.push_back(p);
          }
          path.push_back(goal);
          r.improvements.emplace_back(t, std::move(path));
        }
      });
  solveStart = Clock::now();
  size_t iterations = 0;
  const ob::PlannerStatus status =
      seeded ? ss.solve(ob::PlannerTerminationCondition(
                   [&iterations, &options] { return iterations++ >= options.iterations; }))
             : ss.solve(options.timeBudget);
  r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  r.status = status.asString();

  ob::PlannerData data(si);
  ss.getPlannerData(data);
  r.vertices = data.numVertices();

  if (status == ob::PlannerStatus::EXACT_SOLUTION && ss.haveExactSolutionPath()) {
    for (const ob::State* s : ss.getSolutionPath().getStates()) r.path.push_back(toVec(s));
    for (size_t i = 1; i < r.path.size(); ++i)
      r.cost += moveCost(field, r.path[i - 1], r.path[i], options.samPieceKm);
    r.total = r.cost.weighted(k);
    r.found = !r.cost.lethal && r.path.size() >= 2;
  }
  return r;
}

}  // namespace uav::planner

#pragma once
/// OMPL's asymptotically optimal sampling planners (RRT*, PRM*, BIT*) in the plane, with the
/// paper's cost as the optimisation objective: the comparison's second baseline
/// (docs/comparison.md), and (RRT*) the planning method "rrtstar". OMPL stays behind this header.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "planner/cost/edge_cost.h"
#include "planner/geometry.h"
#include "planner/threat_field.h"

namespace uav::planner {

enum class OmplAlgorithm { RRTstar, PRMstar, BITstar };

const char* toString(OmplAlgorithm a);

struct OmplOptions {
  OmplAlgorithm algorithm = OmplAlgorithm::RRTstar;
  double timeBudget = 0.2;    ///< s of wall time given to solve(); the planners are anytime
  double samPieceKm = 100.0;  ///< as GridOptions::samPieceKm: the planner's costPieceLength()
  /// When > 0, the budget is this many iterations of the planner's loop instead of a time, and
  /// the sampler and the planner draw from RNGs seeded with `seed` (RRT* only): the same
  /// request then gives the same path on every run, whatever else the process planned before.
  size_t iterations = 0;
  uint32_t seed = 1;
  double rangeKm = 0.0;  ///< RRT*'s longest motion, km; 0 = OMPL's default
  /// Keep every improving solution the planner reports (RRT*, BIT*), with its time.
  bool recordImprovements = false;
  /// Every planner parameter is OMPL's default (RRT*: range 0.2 x the space's extent, goal
  /// bias 0.05, rewire factor 1.1, k-nearest, no pruning or informed sampling).
};

struct OmplResult {
  bool found = false;  ///< an exact solution (OMPL's approximate ones do not count)
  std::string status;  ///< OMPL's PlannerStatus as text
  Polyline path;       ///< the solution path's states, start to goal (not simplified)
  CostParts cost;      ///< own cost: sum of moveCost over the path's motions
  double total = std::numeric_limits<double>::infinity();  ///< cost.weighted(k)
  double seconds = 0.0;                                    ///< wall time of setup + solve
  double firstSolution =
      NAN;  ///< s from the start of solve() to the first solution (NaN: none reported)
  double firstTotal = NAN;  ///< own J (the objective's cost) of that first solution
  size_t vertices = 0;      ///< states in the planner's tree / roadmap at the end
  /// With recordImprovements: (s since the start of solve(), path) of each better solution.
  std::vector<std::pair<double, Polyline>> improvements;
};

/// Silences OMPL's console (LOG_WARN: warnings and errors only) and seeds its global RNG.
/// Call once per process, before the first plan: OMPL derives every RNG's seed from this one,
/// and warns if it is changed after random numbers have been drawn. Time-budgeted runs still
/// differ from run to run, because how many samples fit in the budget depends on the machine.
void initOmpl(std::uint32_t seed);

/// Plans from start to goal in the battlefield rectangle. A state is valid when it keeps outside
/// every kill zone (radarMargin > 0); a motion is valid when its whole segment does, checked
/// exactly (distance from the segment to each radar), not at sampled points. The objective's
/// motion cost is moveCost(a, b, samPieceKm).weighted(k), its heuristics (1 - k) x distance.
OmplResult planOmpl(const ThreatField& field, const Vec2& start, const Vec2& goal, double k,
                    const OmplOptions& options);

}  // namespace uav::planner

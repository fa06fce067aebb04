#pragma once
/// Continuous refinement of a path: moves its vertices to lower the paper's J, read as the
/// integral of (1 - k) + k * threat density along the path (threat_density.h), while keeping out
/// of every kill zone and inside the battlefield. The string method: in rounds, the path is
/// resampled evenly and each vertex moves along its normal, by Newton steps on the exact
/// tridiagonal Hessian (Levenberg-Marquardt damped), so a round converges in a few steps.
#include <vector>

#include "planner/cost/threat_density.h"
#include "planner/geometry.h"
#include "planner/threat_field.h"
#include "planner/threat_index.h"

namespace uav::planner {

struct OptimiserSettings {
  double k = 0.5;
  /// Width of the band outside every kill circle in which a quadratic penalty pushes the path
  /// out, km. The optimum of a path hugging a circle (k near 0) sits about this far out.
  double marginKm = 0.4;
  /// Vertices of the path in each round: coarse first (fast, moves far), then fine (accurate).
  std::vector<size_t> roundPoints = {32, 64, 128, 128};
  int iterationsPerRound = 40;  ///< Newton steps, at most
};

/// What an optimisation did.
struct OptimiserResult {
  Polyline path;          ///< start to goal; safe (outside every kill zone, in the battlefield)
  double objective = 0;   ///< its J by the density integral (3-point Gauss per segment)
  int iterations = 0;     ///< Newton steps over all rounds
  bool improved = false;  ///< false: the input was returned unchanged
};

class PathOptimiser {
 public:
  /// `lethal` must be an index of `field` (any reach).
  PathOptimiser(const ThreatField& field, const ThreatDensity& density, const ThreatIndex& lethal);

  /// Refines `path` (start and goal kept). The result is the best safe path seen: the input if
  /// no refinement of it is both cheaper and safe.
  OptimiserResult optimise(const Polyline& path, const OptimiserSettings& settings) const;

  /// J of a polyline by the density integral, as the optimiser measures it.
  double objective(const Polyline& path, double k) const;
  /// True when every segment keeps outside every kill zone and every point is in the field.
  bool safe(const Polyline& path) const;

 private:
  const ThreatField& field_;
  const ThreatDensity& density_;
  const ThreatIndex& lethal_;
};

/// `path` resampled at `segments` + 1 points evenly spaced along its length (ends kept).
Polyline resample(const Polyline& path, size_t segments);

}  // namespace uav::planner

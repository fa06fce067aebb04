#pragma once
/// The paper's improved artificial potential field (equations 6-9): local tracks that join the
/// start to the Voronoi roadmap and the roadmap to a target that lies off it.
#include <numbers>
#include <string_view>

#include "planner/geometry.h"
#include "planner/threat_field.h"
#include "planner/threat_index.h"

namespace uav::planner {

/// Parameters of the improved APF. Defaults are tuned for the 4000 km battlefield
/// (docs/planner.md).
struct ApfParams {
  double xi = 1.0;      ///< attraction gain, equation (6)
  double eta = 50.0;    ///< repulsion gain, equation (7)
  double rho0 = 150.0;  ///< influence distance beyond a threat's edge, km
  double n = 2.0;       ///< exponent of rho_g in the repulsion, > 0
  double step = 1.0;    ///< fixed step, km (the paper's 1 km)
  double maxTurn =
      std::numbers::pi / 3;    ///< largest heading change per step, rad (the paper's 60 degrees)
  double goalTolerance = 1.5;  ///< arrival when this close to the goal, km
  size_t maxSteps = 20000;     ///< hard bound on the walk
  size_t stallWindow = 400;  ///< steps without getting closer to the goal that mean a local minimum
};

enum class ApfStatus {
  Reached,          ///< within goalTolerance; the last point is the goal itself
  LocalMinimum,     ///< no progress towards the goal for stallWindow steps (trap or oscillation)
  EnteredKillZone,  ///< the next step would cross a radar's kill zone
  StepLimit,        ///< maxSteps used up while still making progress
};

std::string_view toString(ApfStatus s);

struct ApfResult {
  ApfStatus status = ApfStatus::LocalMinimum;
  Polyline path;         ///< from the start; ends at the goal when Reached
  double maxTurn = 0.0;  ///< largest heading change between consecutive steps, rad
};

/// The force of equations (6)-(9) at p, for a goal: attraction xi * rho_g towards the goal, and
/// for each threat within rho0 of its edge F_rep1 away from it plus F_rep2 towards the goal.
/// rho is measured from the threat's edge (kill circle of a radar, the site of a SAM), so the
/// repulsion grows without bound at the kill-zone border rather than at the radar's centre.
Vec2 apfForce(const ThreatField& field, const ApfParams& params, const Vec2& p, const Vec2& goal);
/// The same, visiting only the threats the index finds near p (identical result). The index
/// (which holds the threats' positions and edges) must have a reach of at least params.rho0.
Vec2 apfForce(const ThreatIndex& index, const ApfParams& params, const Vec2& p, const Vec2& goal);

/// Walks from start towards goal in fixed steps along the APF force, turning at most maxTurn
/// per step from the current heading. initialHeading (rad) is the heading the UAV already has;
/// NaN means free (the first step may point anywhere).
ApfResult runApf(const ThreatField& field, const ApfParams& params, const Vec2& start,
                 const Vec2& goal, double initialHeading);
/// The same with a prebuilt index of the field (reach >= params.rho0): the planner runs many
/// walks through one field.
ApfResult runApf(const ThreatIndex& index, const ApfParams& params, const Vec2& start,
                 const Vec2& goal, double initialHeading);

}  // namespace uav::planner

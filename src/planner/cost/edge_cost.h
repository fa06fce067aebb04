#pragma once
/// The paper's edge cost (section 3.1, equations 1-4): fuel, radar and SAM threat of a segment.
#include <limits>

#include "planner/cost/threat_sums.h"
#include "planner/geometry.h"
#include "planner/threat_field.h"
#include "planner/threat_index.h"

namespace uav::planner {

/// The parts of a cost. Fuel is km; radar and SAM are the paper's dimensionless threat terms.
struct CostParts {
  double fuel = 0.0;    ///< J_fuel = L, km
  double radar = 0.0;   ///< J_radar, equation (1) as docs/paper-notes.md reads it
  double sam = 0.0;     ///< J_missile, equation (2)
  bool lethal = false;  ///< the segment comes within r0 of a radar: J_radar = infinity

  double threat() const { return lethal ? std::numeric_limits<double>::infinity() : radar + sam; }
  /// Equation (4): J = k * J_threat + (1 - k) * J_fuel, k in [0, 1]. Infinite when lethal, for
  /// every k (k = 0 must not turn infinity * 0 into NaN and make a kill zone free).
  double weighted(double k) const {
    if (lethal) return std::numeric_limits<double>::infinity();
    return k * (radar + sam) + (1.0 - k) * fuel;
  }
  CostParts& operator+=(const CostParts& o) {
    fuel += o.fuel;
    radar += o.radar;
    sam += o.sam;
    lethal = lethal || o.lethal;
    return *this;
  }
};

/// The sample points of the paper: 1/6, 1/2 and 5/6 of the edge.
inline constexpr double kSampleFractions[3] = {1.0 / 6.0, 0.5, 5.0 / 6.0};

/// Cost parts of flying the segment [a, b] through the threat field.
///   fuel  = L
///   radar = (L/3) * sum_j gain_j * (1/d^4 at 1/6, 1/2, 5/6), d the distance to radar j
///   sam   = sum_j K_j * (dh_j/d at 1/6, 1/2, 5/6), d the 3-D slant distance to site j
///   lethal when the true distance from the segment to a radar is at most its r0.
/// The SAM distance is the slant range sqrt(ground^2 + dh^2), which keeps dh/d in [0, 1] and
/// finite when a sample point lies over the site; for the usual d >> dh it equals the paper's d.
CostParts segmentCost(const ThreatField& field, const Vec2& a, const Vec2& b);
/// The same parts with the threat sums from `sums` (exact on small fields, within its stated
/// relative error at scale) and the kill-zone test from `index` (exact): O(near threats), not
/// O(threats).
CostParts segmentCost(const ThreatSums& sums, const ThreatIndex& index, const Vec2& a,
                      const Vec2& b);

/// Where a segment's threat terms come from: the exact loops over the field where the sums are
/// exact (small fields: the paper's numbers bit for bit), else the split sums and the kill-zone
/// index. Planner::costModel() gives the planner's; a field alone gives the exact loops.
struct CostModel {
  const ThreatField& field;
  const ThreatSums* sums = nullptr;    ///< null, or exact(): the loops over `field`
  const ThreatIndex* index = nullptr;  ///< of `field`: the kill-zone tests with the sums

  CostParts segment(const Vec2& a, const Vec2& b) const {
    if (sums == nullptr || index == nullptr || sums->exact()) return segmentCost(field, a, b);
    return segmentCost(*sums, *index, a, b);
  }
};

/// Cost parts of a polyline costed as the paper costs an edge, in pieces: the polyline is cut
/// into ceil(length / pieceLength) pieces of equal arc length, and each piece's chord is costed
/// with segmentCost. Used for the APF connectors, whose 1 km steps would otherwise each add a
/// full SAM term (equation 2 does not scale with length). Lethal when any step is lethal.
CostParts polylineCost(const ThreatField& field, const Polyline& line, double pieceLength);
/// The same with a prebuilt index of `field` for the per-step kill-zone checks.
CostParts polylineCost(const ThreatField& field, const ThreatIndex& index, const Polyline& line,
                       double pieceLength);
/// The same with the pieces costed by `model`.
CostParts polylineCost(const CostModel& model, const ThreatIndex& index, const Polyline& line,
                       double pieceLength);

}  // namespace uav::planner

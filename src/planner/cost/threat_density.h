#pragma once
/// The paper's threat cost as a density along the path: what one km flown at a point costs.
/// Its integral along a path is the threat part of the fine yardstick (fine_cost.h) in the limit
/// of short moves, so minimising the integral minimises J_fine. The refined method optimises it
/// and the corridor graph costs its arcs with it.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "planner/cost/edge_cost.h"
#include "planner/geometry.h"
#include "planner/threat_field.h"

namespace uav::planner {

/// How much of the density to compute: its value, also its gradient, also its Hessian.
enum class Derivatives { None, Gradient, Hessian };

/// The density at one point: per km flown, and its derivatives (per km, per km of displacement).
struct DensityValue {
  double radar = 0.0;                                 ///< sum_j g_j / d_j^4
  double sam = 0.0;                                   ///< (3 / P) sum_j K_j dh_j / slant_j
  Vec2 gradient{0.0, 0.0};                            ///< of radar + sam (when asked for)
  Eigen::Matrix2d hessian = Eigen::Matrix2d::Zero();  ///< of radar + sam (when asked for)
  double threat() const { return radar + sam; }
};

/// radar(p) = sum_j g_j / d_j^4 over the radars, d the distance to radar j, km;
/// sam(p) = (3 / P) sum_j K_j dh_j / sqrt(d_j^2 + dh_j^2) over the SAM sites.
/// Equation (1) with its three samples per move is the midpoint rule for the first integral;
/// equation (2) samples K dh / d three times per segment, and the fine yardstick gives a move of
/// length L the share L / P of one segment's SAM term, P the planner's piece length: per km,
/// 3 / P times the density.
///
/// Up to 64 threats the sums are exact. Beyond, each kernel is split by a smooth (C2) step from
/// R to 3R into a near part (exact, over the threats in nearby buckets) and a far part whose sum
/// over all threats is smooth and is sampled on a grid of spacing R / 4, interpolated
/// bicubically (Catmull-Rom, so value and gradient are continuous). R is chosen so that about 32
/// threats lie within 3R of a point. The far part is a small share of the density wherever a
/// threat is near; the test bounds the total's relative error (threat_density_test.cpp).
class ThreatDensity {
 public:
  /// `samPieceKm` is P, Planner::costPieceLength().
  ThreatDensity(const ThreatField& field, double samPieceKm);

  /// The density at p, with the derivatives asked for.
  DensityValue at(const Vec2& p, Derivatives want = Derivatives::None) const;
  DensityValue at(const Vec2& p, bool withGradient) const {
    return at(p, withGradient ? Derivatives::Gradient : Derivatives::None);
  }
  /// The same by the exact sums over every threat (the reference the split is tested against).
  DensityValue exactAt(const Vec2& p, Derivatives want = Derivatives::None) const;
  DensityValue exactAt(const Vec2& p, bool withGradient) const {
    return exactAt(p, withGradient ? Derivatives::Gradient : Derivatives::None);
  }

  /// Fuel, radar and SAM cost of the straight segment [a, b], integrated by 3-point
  /// Gauss-Legendre on pieces of at most `pieceKm` (at least one piece). Not lethal-checked.
  CostParts segment(const Vec2& a, const Vec2& b, double pieceKm) const;
  /// The same along a polyline.
  CostParts polyline(const Polyline& line, double pieceKm) const;

  double samPieceKm() const { return samPiece_; }
  /// The split distance R, km; 0 when the sums are exact.
  double splitKm() const { return split_; }

 private:
  struct Source {
    Vec2 position;
    double gain;     ///< g (radar) or (3 / P) K dh (SAM)
    double height2;  ///< dh^2 for a SAM site; < 0 marks a radar
  };
  /// Adds source s's kernel (times 1 - step for the near part, the step for the far part) at p.
  /// Template parameters, so that the innermost loops carry no branches on them.
  template <Derivatives Want, int Part>
  void add(const Source& s, const Vec2& p, DensityValue& v) const;
  template <Derivatives Want>
  DensityValue exact(const Vec2& p) const;
  template <Derivatives Want>
  DensityValue split(const Vec2& p) const;
  /// The far grid by FFT convolution of the stepped kernel (large fields).
  void farByConvolution();
  void buildSplit(const Rect& rect);
  /// Adds the far sums (radar and SAM) at p, and the derivatives of their total, to v.
  void addFar(const Vec2& p, Derivatives want, DensityValue& v) const;

  std::vector<Source> sources_;
  double samPiece_;
  double split_ = 0.0;  ///< R
  // Near part: for each bucket of size R, the sources within 3R of it, copied in source order
  // (CSR: bucket b's are bucketSources_[bucketStart_[b] .. bucketStart_[b + 1])).
  Vec2 bucketOrigin_{0.0, 0.0};
  int bucketNx_ = 0, bucketNy_ = 0;
  std::vector<uint32_t> bucketStart_;
  std::vector<Source> bucketSources_;
  // Far part: radar and SAM sums on a grid of spacing h, over the field and two nodes beyond.
  Vec2 gridOrigin_{0.0, 0.0};
  double gridStep_ = 1.0;
  int gridNx_ = 0, gridNy_ = 0;
  std::vector<double> farRadar_, farSam_;
};

/// Nodes and weights of 3-point Gauss-Legendre quadrature on [0, 1].
inline constexpr double kGaussNodes[3] = {0.5 - 0.3872983346207417, 0.5, 0.5 + 0.3872983346207417};
inline constexpr double kGaussWeights[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};

}  // namespace uav::planner

#pragma once
/// Sums of a radial kernel over many weighted points, at many query points, in
/// O(points + queries x near points + G log G) instead of O(points x queries).
///
/// The kernel K(d) is split into a short-range part, which decays like a Gaussian and is summed
/// exactly over the points within a cutoff of the query, and a smooth long-range part, summed on
/// a regular grid (particle-particle particle-mesh): the point weights are spread onto the grid
/// by m-point Lagrange interpolation, convolved with the long-range kernel sampled at the grid
/// offsets (aperiodic, by FFT with zero padding: exact up to rounding), and interpolated back to
/// the query by the same Lagrange weights. The only approximations are the cutoff (bounded by
/// the kernel's decay) and the double interpolation of the long-range kernel, whose error falls
/// like (h / a)^m with the grid spacing h and the kernel's smoothing length a.
/// docs/planner.md ("Threat sums at scale") gives the derivation and the measured errors.
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "planner/geometry.h"

namespace uav::planner {

/// The radar term 1 / d^4, split at the smoothing length a:
/// 1/d^4 = e^{-u}(1 + u)/d^4 + (1 - e^{-u}(1 + u))/d^4, u = d^2 / a^2.
/// (The Laplace form 1/d^4 = \int_0^inf t e^{-d^2 t} dt cut at t = 1/a^2.)
struct InverseFourthKernel {
  double a = 1.0;
  double exact(double d2) const { return 1.0 / (d2 * d2); }
  double shortRange(double d2) const;
  /// shortRange from a table of e^{-u}(1 + u) (kernel_table.h): within 7.5e-9 of exact(d2),
  /// relative; what the sums' hot loop adds per threat.
  double nearTerm(double d2) const;
  /// nearTerm at d2[0] .. d2[n - 1], each to the last bit, two at a time.
  void nearTerms(const double* d2, double* out, size_t n) const;
  double longRange(double d2) const;
  /// A distance beyond which shortRange(d^2) <= tail * exact(d^2) (its relative decay).
  double cutoff(double tail) const;
};

/// The SAM term 1 / sqrt(d^2 + H^2) of sites at the same relative height H (the distance in
/// 3-D from the UAV to the site), split at b: erfc(r/b)/r + erf(r/b)/r, r = sqrt(d^2 + H^2).
struct InverseSlantKernel {
  double b = 1.0;
  double height = 0.0;
  double exact(double d2) const { return 1.0 / std::sqrt(d2 + height * height); }
  double shortRange(double d2) const;
  /// shortRange from a table of erfc: within 6.9e-10 of exact(d2), relative.
  double nearTerm(double d2) const;
  /// nearTerm at d2[0] .. d2[n - 1], each to the last bit, two at a time.
  void nearTerms(const double* d2, double* out, size_t n) const;
  double longRange(double d2) const;
  double cutoff(double tail) const;
};

/// The far part of ThreatDensity's near/far split (threat_density.h): the radar kernel 1/d^4 or
/// the SAM kernel 1/sqrt(d^2 + dh^2) times a C2 step in d^2, 0 up to d = r and 1 from d = 3r
/// (stepWeight). Only its long-range part is used (SplitSum::farPart): ThreatDensity sums the
/// rest, (1 - step) K, itself, threat by threat.
struct SteppedKernel {
  double r = 1.0;
  double height = -1.0;  ///< dh of the SAM sites; < 0 for radars
  double exact(double d2) const {
    return height < 0.0 ? 1.0 / (d2 * d2) : 1.0 / std::sqrt(d2 + height * height);
  }
  double shortRange(double d2) const { return (1.0 - stepWeight(d2, r * r)) * exact(d2); }
  double nearTerm(double d2) const { return shortRange(d2); }
  void nearTerms(const double* d2, double* out, size_t n) const {
    for (size_t k = 0; k < n; ++k) out[k] = nearTerm(d2[k]);
  }
  double longRange(double d2) const {
    const double w = stepWeight(d2, r * r);
    return w > 0.0 ? w * exact(d2) : 0.0;  // 0, not 0 * infinity, at d = 0
  }
  double cutoff(double) const { return 3.0 * r; }
  /// The step: t^3 (10 - 15 t + 6 t^2), t = (q - r^2) / (8 r^2) clamped to [0, 1], q = d^2.
  /// ThreatDensity's step (with its derivatives) is the same expression.
  static double stepWeight(double q, double r2) {
    const double t = (q - r2) / (8.0 * r2);
    if (t <= 0.0) return 0.0;
    if (t >= 1.0) return 1.0;
    return t * t * t * (10.0 - 15.0 * t + 6.0 * t * t);
  }
};

/// How finely the long-range part is gridded. The interpolation uses 12 points per axis (fixed:
/// split_sum.cpp's kOrder).
struct SplitGrid {
  double smoothing = 1.0;              ///< a (or b), km
  double spacingOverSmoothing = 0.25;  ///< h / a
  double tail = 1e-9;  ///< short-range part neglected below this share of the kernel
};

template <class Kernel>
class SplitSum {
 public:
  /// `region` is where queries will lie; a query outside it is summed exactly (correct, slow).
  SplitSum(Kernel kernel, std::vector<Vec2> points, std::vector<double> weights, const Rect& region,
           const SplitGrid& grid);

  /// sum_j w_j K(|q - x_j|^2). A query exactly on a point gives +infinity (for 1/d^4).
  double operator()(const Vec2& q) const;
  /// The sums at three points at once (an edge's sample points), each equal to operator() at
  /// its point bit for bit: the threats near all three are fetched once, not three times.
  void operator()(const std::array<Vec2, 3>& q, std::array<double, 3>& out) const;
  /// The same, summed point by point (the reference the tests hold the grid to).
  double exact(const Vec2& q) const;

  /// Adds a point after construction (a pop-up threat). The grid is kept: the point joins a list
  /// summed exactly at every query, so the sums stay within their bound.
  void add(const Vec2& p, double w);
  /// Removes the point at p of weight w: an added one leaves its list; a gridded one leaves the
  /// short-range bins, and its long-range part (smooth, bounded by its value at d = 0) is
  /// subtracted at every query, so no query near p cancels two large terms. False when there is
  /// no such point.
  bool remove(const Vec2& p, double w);

  /// The long-range part alone at q, from the grid; false when q is off it.
  bool farPart(const Vec2& q, double& out) const { return farSum(q, out); }
  size_t gridNodes() const { return phi_.size(); }
  const Kernel& kernel() const { return kernel_; }
  double cutoff() const { return cutoff_; }

 private:
  double nearSum(const Vec2& q) const;
  /// Adds to sums[i] the short-range terms of the binned points begin .. end - 1 within the
  /// cutoff of q[i], i < Q, in the points' order.
  template <int Q>
  void addNearTerms(uint32_t begin, uint32_t end, const Vec2* q, double* sums) const;
  /// Adds the threats added and removed since construction to the sum at q, one by one in
  /// their lists' order (the single and the three-point queries round alike).
  void addChanges(const Vec2& q, double& sum) const;
  /// nearSum at each of three points, in one pass over the bins around them all.
  void nearSums(const std::array<Vec2, 3>& q, std::array<double, 3>& out) const;
  bool farSum(const Vec2& q, double& out) const;  ///< false when q is off the grid

  Kernel kernel_;
  std::vector<Vec2> points_;
  std::vector<double> weights_;
  // Short range: the points sorted into square bins of side >= cutoff.
  double cutoff_ = 0.0;
  double binSize_ = 1.0;
  Vec2 binOrigin_{0.0, 0.0};
  int binsX_ = 1, binsY_ = 1;
  std::vector<uint32_t> binStart_;  ///< CSR offsets into binnedPoints_
  std::vector<Vec2> binnedPoints_;
  std::vector<double> binnedWeights_;
  // Long range: the convolved grid, phi_[ix * ny_ + iy].
  double h_ = 1.0;
  Vec2 gridOrigin_{0.0, 0.0};
  int nx_ = 0, ny_ = 0;
  std::vector<double> phi_;
  // Changes since construction (add, remove).
  std::vector<Vec2> addedPoints_, removedPoints_;
  std::vector<double> addedWeights_, removedWeights_;
};

extern template class SplitSum<InverseFourthKernel>;
extern template class SplitSum<InverseSlantKernel>;
extern template class SplitSum<SteppedKernel>;

}  // namespace uav::planner

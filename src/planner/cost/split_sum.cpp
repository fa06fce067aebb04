#include "planner/cost/split_sum.h"

#include <fftw3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <limits>
#include <memory>
#include <mutex>
#include <new>

#include "planner/cost/huge_pages.h"
#include "planner/cost/kernel_table.h"

namespace uav::planner {
namespace {

constexpr double kSqrtPi = 1.7724538509055160273;

/// Smallest size >= n whose prime factors are 2, 3, 5 and 7 (FFTW is fastest on those).
int fftSize(int n) {
  for (int m = std::max(n, 1);; ++m) {
    int r = m;
    for (int p : {2, 3, 5, 7}) {
      while (r % p == 0) r /= p;
    }
    if (r == 1) return m;
  }
}

/// Largest x with decreasing g(x) > tail, by bisection on [0, hi].
template <class F>
double solveDecay(F g, double tail, double hi) {
  double lo = 0.0;
  while (g(hi) > tail) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) > tail ? lo : hi) = mid;
  }
  return hi;
}

/// Lagrange weights of the m nodes around t (in grid units): node i0 + k gets w[k].
template <int M>
int lagrange(double t, std::array<double, M>& w) {
  const int i0 = floorClamped(t, -(1 << 30), 1 << 30) - (M / 2 - 1);
  const double tau = t - i0;
  static const std::array<double, M> inverseDenominators = [] {
    std::array<double, M> d{};
    for (int k = 0; k < M; ++k) {
      double p = 1.0;
      for (int j = 0; j < M; ++j) {
        if (j != k) p *= static_cast<double>(k - j);
      }
      d[k] = 1.0 / p;
    }
    return d;
  }();
  std::array<double, M> prefix{}, suffix{};
  prefix[0] = 1.0;
  for (int k = 1; k < M; ++k) prefix[k] = prefix[k - 1] * (tau - (k - 1));
  suffix[M - 1] = 1.0;
  for (int k = M - 2; k >= 0; --k) suffix[k] = suffix[k + 1] * (tau - (k + 1));
  for (int k = 0; k < M; ++k) w[k] = prefix[k] * suffix[k] * inverseDenominators[k];
  return i0;
}

constexpr int kOrder = 12;  // Lagrange points per axis: h/a = 1/4 meets 1e-6 (docs/planner.md)

/// FFTW's planner is not thread-safe; plans are made under this lock (execution is).
std::mutex& fftwPlannerLock() {
  static std::mutex m;
  return m;
}

/// Threads of the large transforms: two, whatever the machine, so that a plan (and its
/// rounding) is the same on every machine with the same instruction set. Small grids (fields of
/// a few thousand threats) are faster on one.
int fftThreads(size_t points) {
  static const bool ready = fftw_init_threads() != 0;
  return ready && points >= (size_t{1} << 20) ? 2 : 1;
}

struct BufferFree {
  void operator()(void* p) const { std::free(p); }
};
template <class T>
using FftwBuffer = std::unique_ptr<T[], BufferFree>;
/// A transform buffer, aligned for FFTW's SIMD codelets, on huge pages when large
/// (huge_pages.h: each grid's buffers are new, built once per field).
template <class T>
FftwBuffer<T> fftwAlloc(size_t n) {
  return FftwBuffer<T>(static_cast<T*>(hugePageAlloc(sizeof(T) * std::max<size_t>(n, 1))));
}

}  // namespace

double InverseFourthKernel::shortRange(double d2) const {
  const double u = d2 / (a * a);
  return std::exp(-u) * (1.0 + u) / (d2 * d2);
}

namespace {
/// e^{-u}(1 + u), the radar kernel's short-range share, on u = d^2 / a^2 in [0, 45] (beyond,
/// below 2e-18). 32 steps per unit: error at most (1/32)^4 / 384 * max|f^(4)| = 3 -> 7.5e-9.
/// (Tables at namespace scope, not function statics: no guard to test in the hot loop. Built
/// before main; no split sum is built during static initialisation.)
const CubicTable kRadarDecay([](double u) { return std::exp(-u) * (1.0 + u); },
                             [](double u) { return -u * std::exp(-u); }, 45.0, 32);
/// erfc(x), the SAM kernel's short-range share, on x = r / b in [0, 6.5] (beyond, below 5e-20).
/// 64 steps per unit: error at most (1/64)^4 / 384 * max|erfc^(4)| = 4.405 -> 6.9e-10.
const CubicTable kSamDecay([](double x) { return std::erfc(x); },
                           [](double x) { return -2.0 / kSqrtPi * std::exp(-x * x); }, 6.5, 64);
}  // namespace

double InverseFourthKernel::nearTerm(double d2) const {
  return kRadarDecay(d2 / (a * a)) / (d2 * d2);
}

double InverseSlantKernel::nearTerm(double d2) const {
  const double r = std::sqrt(d2 + height * height);
  return kSamDecay(r / b) / r;
}

// The two below are nearTerm's expressions two lanes at a time (divpd and sqrtpd give the same
// IEEE results as their one-lane forms), an odd last term alone: the divisions, two a term,
// were what the near sums waited on.
void InverseFourthKernel::nearTerms(const double* d2, double* out, size_t n) const {
  size_t k = 0;
#ifdef __SSE2__
  const __m128d a2 = _mm_set1_pd(a * a);
  for (; k + 2 <= n; k += 2) {
    const __m128d q = _mm_loadu_pd(d2 + k);
    const __m128d decay = kRadarDecay(_mm_div_pd(q, a2));
    _mm_storeu_pd(out + k, _mm_div_pd(decay, _mm_mul_pd(q, q)));
  }
#endif
  for (; k < n; ++k) out[k] = nearTerm(d2[k]);
}

void InverseSlantKernel::nearTerms(const double* d2, double* out, size_t n) const {
  size_t k = 0;
#ifdef __SSE2__
  const __m128d h2 = _mm_set1_pd(height * height), bb = _mm_set1_pd(b);
  for (; k + 2 <= n; k += 2) {
    const __m128d r = _mm_sqrt_pd(_mm_add_pd(_mm_loadu_pd(d2 + k), h2));
    _mm_storeu_pd(out + k, _mm_div_pd(kSamDecay(_mm_div_pd(r, bb)), r));
  }
#endif
  for (; k < n; ++k) out[k] = nearTerm(d2[k]);
}

double InverseFourthKernel::longRange(double d2) const {
  const double u = d2 / (a * a);
  const double a4 = a * a * a * a;
  if (u < 0.05) {
    // (1 - e^{-u}(1 + u)) / u^2 = sum_{n>=2} (-1)^{n+1} (n - 1)/n! u^{n-2}; the closed form
    // cancels here. Truncated after u^5: error below 1e-12 relative.
    return (0.5 +
            u * (-1.0 / 3.0 +
                 u * (1.0 / 8.0 + u * (-1.0 / 30.0 + u * (1.0 / 144.0 + u * (-1.0 / 840.0)))))) /
           a4;
  }
  return (-std::expm1(-u) - u * std::exp(-u)) / (d2 * d2);
}

double InverseFourthKernel::cutoff(double tail) const {
  // shortRange / exact = e^{-u}(1 + u), decreasing in u.
  const double u = solveDecay([](double x) { return std::exp(-x) * (1.0 + x); }, tail, 16.0);
  return a * std::sqrt(u);
}

double InverseSlantKernel::shortRange(double d2) const {
  const double r = std::sqrt(d2 + height * height);
  return std::erfc(r / b) / r;
}

double InverseSlantKernel::longRange(double d2) const {
  const double r = std::sqrt(d2 + height * height);
  const double x = r / b;
  if (x < 1e-4) return 2.0 / (kSqrtPi * b) * (1.0 - x * x / 3.0);  // erf(x)/x near 0
  return std::erf(x) / r;
}

double InverseSlantKernel::cutoff(double tail) const {
  // shortRange / exact = erfc(r / b), decreasing in r >= d: the cutoff in d is safe.
  return b * solveDecay([](double x) { return std::erfc(x); }, tail, 4.0);
}

template <class Kernel>
SplitSum<Kernel>::SplitSum(Kernel kernel, std::vector<Vec2> points, std::vector<double> weights,
                           const Rect& region, const SplitGrid& grid)
    : kernel_(kernel), points_(std::move(points)), weights_(std::move(weights)) {
  Rect box = region;
  for (const Vec2& p : points_) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }

  // Short range: bins of half the cutoff, so a query visits the 5 x 5 around its own.
  cutoff_ = kernel_.cutoff(grid.tail);
  binSize_ = 0.5 * cutoff_;
  binOrigin_ = box.min;
  const auto binsAlong = [&](double extent) {
    return static_cast<int>(std::min(4096.0, std::floor(extent / binSize_) + 1.0));
  };
  binsX_ = binsAlong(box.width());
  binsY_ = binsAlong(box.height());
  binSize_ = std::max({binSize_, box.width() / binsX_, box.height() / binsY_});  // cap on bins
  const auto binOf = [&](const Vec2& p) {
    const int ix = clampedCell((p.x() - binOrigin_.x()) / binSize_, binsX_);
    const int iy = clampedCell((p.y() - binOrigin_.y()) / binSize_, binsY_);
    return static_cast<size_t>(ix) * binsY_ + iy;
  };
  binStart_.assign(static_cast<size_t>(binsX_) * binsY_ + 1, 0);
  for (const Vec2& p : points_) ++binStart_[binOf(p) + 1];
  for (size_t i = 1; i < binStart_.size(); ++i) binStart_[i] += binStart_[i - 1];
  binnedPoints_.resize(points_.size());
  binnedWeights_.resize(points_.size());
  {
    std::vector<uint32_t> fill(binStart_.begin(), binStart_.end() - 1);
    for (size_t j = 0; j < points_.size(); ++j) {  // stable: the points' order within a bin
      const uint32_t at = fill[binOf(points_[j])]++;
      binnedPoints_[at] = points_[j];
      binnedWeights_[at] = weights_[j];
    }
  }

  // Long range: a grid covering the points and the region with room for the stencils.
  h_ = grid.smoothing * grid.spacingOverSmoothing;
  const double margin = (kOrder / 2 + 1) * h_;
  gridOrigin_ = box.min - Vec2(margin, margin);
  nx_ = ceilCount((box.width() + 2.0 * margin) / h_, 1, 1 << 28) + 1;
  ny_ = ceilCount((box.height() + 2.0 * margin) / h_, 1, 1 << 28) + 1;
  const int px = fftSize(2 * nx_), py = fftSize(2 * ny_);
  // In-place transforms (rows padded to 2 (py / 2 + 1) doubles, the spectrum's length): two
  // buffers instead of four. At 100,000 threats each is 52 MB, and touching fresh memory (page
  // faults and zeroing) was most of the grids' time.
  const int pyc = py / 2 + 1, row = 2 * pyc;
  const size_t stored = static_cast<size_t>(px) * row, spectrum = static_cast<size_t>(px) * pyc;
  auto charges = fftwAlloc<double>(stored);
  auto kernelGrid = fftwAlloc<double>(stored);
  auto* chargeSpectrum = reinterpret_cast<fftw_complex*>(charges.get());
  auto* kernelSpectrum = reinterpret_cast<fftw_complex*>(kernelGrid.get());
  std::fill(charges.get(), charges.get() + stored, 0.0);
  std::array<double, kOrder> wx{}, wy{};
  for (size_t j = 0; j < points_.size(); ++j) {
    const int ix0 = lagrange<kOrder>((points_[j].x() - gridOrigin_.x()) / h_, wx);
    const int iy0 = lagrange<kOrder>((points_[j].y() - gridOrigin_.y()) / h_, wy);
    for (int u = 0; u < kOrder; ++u) {
      double* at = charges.get() + static_cast<size_t>(ix0 + u) * row + iy0;
      const double wu = weights_[j] * wx[u];
      for (int v = 0; v < kOrder; ++v) at[v] += wu * wy[v];
    }
  }
  // The kernel at every grid offset (di, dj), |di| < nx, |dj| < ny, stored circularly; it is
  // even in both, so one quadrant is evaluated and mirrored.
  std::fill(kernelGrid.get(), kernelGrid.get() + stored, 0.0);
  for (int di = 0; di < nx_; ++di) {
    for (int dj = 0; dj < ny_; ++dj) {
      const double k = kernel_.longRange(
          h_ * h_ * (static_cast<double>(di) * di + static_cast<double>(dj) * dj));
      const size_t rows[2] = {static_cast<size_t>(di), static_cast<size_t>((px - di) % px)};
      const size_t cols[2] = {static_cast<size_t>(dj), static_cast<size_t>((py - dj) % py)};
      for (size_t r : rows) {
        for (size_t c : cols) kernelGrid[r * row + c] = k;
      }
    }
  }
  fftw_plan forwardCharges, forwardKernel, backward;
  {
    std::lock_guard<std::mutex> lock(fftwPlannerLock());
    fftw_plan_with_nthreads(fftThreads(stored));
    forwardCharges = fftw_plan_dft_r2c_2d(px, py, charges.get(), chargeSpectrum, FFTW_ESTIMATE);
    forwardKernel = fftw_plan_dft_r2c_2d(px, py, kernelGrid.get(), kernelSpectrum, FFTW_ESTIMATE);
    backward = fftw_plan_dft_c2r_2d(px, py, chargeSpectrum, charges.get(), FFTW_ESTIMATE);
  }
  fftw_execute(forwardCharges);
  fftw_execute(forwardKernel);
  const double scale = 1.0 / (static_cast<double>(px) * py);
  for (size_t i = 0; i < spectrum; ++i) {
    const std::complex<double> c(chargeSpectrum[i][0], chargeSpectrum[i][1]);
    const std::complex<double> k(kernelSpectrum[i][0], kernelSpectrum[i][1]);
    const std::complex<double> p = c * k * scale;
    chargeSpectrum[i][0] = p.real();
    chargeSpectrum[i][1] = p.imag();
  }
  fftw_execute(backward);
  {
    std::lock_guard<std::mutex> lock(fftwPlannerLock());
    fftw_destroy_plan(forwardCharges);
    fftw_destroy_plan(forwardKernel);
    fftw_destroy_plan(backward);
  }
  phi_.resize(static_cast<size_t>(nx_) * ny_);
  for (int i = 0; i < nx_; ++i) {
    std::copy_n(charges.get() + static_cast<size_t>(i) * row, ny_,
                phi_.begin() + static_cast<ptrdiff_t>(i) * ny_);
  }
}

template <class Kernel>
template <int Q>
void SplitSum<Kernel>::addNearTerms(uint32_t begin, uint32_t end, const Vec2* q,
                                    double* sums) const {
  // Two passes a chunk of points. The first measures each point's distance to every query and
  // keeps those within the cutoff, with no branch: the slot is written always and kept by
  // counting it. The second sums each query's kept terms in the points' order. One branch a
  // point and query, as the loop had, is a coin toss near the cutoff's circle, and its
  // mispredictions cost more than the terms; the terms and their order are the same, so the
  // sums are too, to the last bit.
  constexpr uint32_t kChunk = 128;
  const double r2 = cutoff_ * cutoff_;
  std::array<double, kChunk> keptD2[Q], keptW[Q];
  for (uint32_t from = begin; from < end; from += kChunk) {
    const uint32_t to = std::min(end, from + kChunk);
    std::array<uint32_t, Q> kept{};
    for (uint32_t j = from; j < to; ++j) {
      const Vec2 x = binnedPoints_[j];
      const double w = binnedWeights_[j];
      for (int i = 0; i < Q; ++i) {
        const double d2 = (x - q[i]).squaredNorm();
        keptD2[i][kept[i]] = d2;
        keptW[i][kept[i]] = w;
        kept[i] += d2 < r2 ? 1u : 0u;
      }
    }
    std::array<double, kChunk> terms;
    for (int i = 0; i < Q; ++i) {
      kernel_.nearTerms(keptD2[i].data(), terms.data(), kept[i]);
      double s = sums[i];
      for (uint32_t k = 0; k < kept[i]; ++k) s += keptW[i][k] * terms[k];
      sums[i] = s;
    }
  }
}

template <class Kernel>
double SplitSum<Kernel>::nearSum(const Vec2& q) const {
  const int cx = floorClamped((q.x() - binOrigin_.x()) / binSize_, -(1 << 30), 1 << 30);
  const int cy = floorClamped((q.y() - binOrigin_.y()) / binSize_, -(1 << 30), 1 << 30);
  double sum = 0.0;
  const int reach = ceilCount(cutoff_ / binSize_, 0, 1 << 30);
  for (int ix = std::max(cx - reach, 0); ix <= std::min(cx + reach, binsX_ - 1); ++ix) {
    const size_t row = static_cast<size_t>(ix) * binsY_;
    const int y0 = std::max(cy - reach, 0), y1 = std::min(cy + reach, binsY_ - 1);
    if (y0 > y1) continue;
    addNearTerms<1>(binStart_[row + y0], binStart_[row + y1 + 1], &q, &sum);
  }
  return sum;
}

template <class Kernel>
bool SplitSum<Kernel>::farSum(const Vec2& q, double& out) const {
  std::array<double, kOrder> wx{}, wy{};
  const double tx = (q.x() - gridOrigin_.x()) / h_, ty = (q.y() - gridOrigin_.y()) / h_;
  if (!(tx >= 0.0 && ty >= 0.0 && tx < nx_ && ty < ny_)) return false;  // also NaN
  const int ix0 = lagrange<kOrder>(tx, wx);
  const int iy0 = lagrange<kOrder>(ty, wy);
  if (ix0 < 0 || iy0 < 0 || ix0 + kOrder > nx_ || iy0 + kOrder > ny_) return false;
  double sum = 0.0;
  for (int u = 0; u < kOrder; ++u) {
    const double* row = phi_.data() + static_cast<size_t>(ix0 + u) * ny_ + iy0;
    double s = 0.0;
    for (int v = 0; v < kOrder; ++v) s += wy[v] * row[v];
    sum += wx[u] * s;
  }
  out = sum;
  return true;
}

template <class Kernel>
void SplitSum<Kernel>::nearSums(const std::array<Vec2, 3>& q, std::array<double, 3>& out) const {
  // The union of the three windows nearSum would visit, in the same order (by bin column, then
  // as the bins store them): each point within the cutoff of a query is added to that query's
  // sum in the order nearSum adds it, so each sum is nearSum's to the last bit.
  int cx0 = 1 << 30, cx1 = -(1 << 30), cy0 = 1 << 30, cy1 = -(1 << 30);
  for (const Vec2& p : q) {
    const int cx = floorClamped((p.x() - binOrigin_.x()) / binSize_, -(1 << 30), 1 << 30);
    const int cy = floorClamped((p.y() - binOrigin_.y()) / binSize_, -(1 << 30), 1 << 30);
    cx0 = std::min(cx0, cx);
    cx1 = std::max(cx1, cx);
    cy0 = std::min(cy0, cy);
    cy1 = std::max(cy1, cy);
  }
  const int reach = ceilCount(cutoff_ / binSize_, 0, 1 << 30);
  if (cx1 - cx0 > 2 * reach || cy1 - cy0 > 2 * reach) {
    // Points far apart (a long edge across a void): the union of their windows would hold far
    // more than the three windows. One by one, the same sums.
    for (int i = 0; i < 3; ++i) out[i] = nearSum(q[i]);
    return;
  }
  out = {0.0, 0.0, 0.0};
  const int y0 = std::max(cy0 - reach, 0), y1 = std::min(cy1 + reach, binsY_ - 1);
  for (int ix = std::max(cx0 - reach, 0); y0 <= y1 && ix <= std::min(cx1 + reach, binsX_ - 1);
       ++ix) {
    const size_t row = static_cast<size_t>(ix) * binsY_;
    addNearTerms<3>(binStart_[row + y0], binStart_[row + y1 + 1], q.data(), out.data());
  }
}

template <class Kernel>
void SplitSum<Kernel>::addChanges(const Vec2& q, double& sum) const {
  for (size_t j = 0; j < removedPoints_.size(); ++j)
    sum -= removedWeights_[j] * kernel_.longRange((removedPoints_[j] - q).squaredNorm());
  for (size_t j = 0; j < addedPoints_.size(); ++j)
    sum += addedWeights_[j] * kernel_.exact((addedPoints_[j] - q).squaredNorm());
}

template <class Kernel>
double SplitSum<Kernel>::operator()(const Vec2& q) const {
  double far = 0.0;
  if (!farSum(q, far)) return exact(q);
  double sum = nearSum(q) + far;
  addChanges(q, sum);
  return sum;
}

template <class Kernel>
void SplitSum<Kernel>::operator()(const std::array<Vec2, 3>& q, std::array<double, 3>& out) const {
  std::array<double, 3> far{};
  bool onGrid = true;
  for (int i = 0; i < 3; ++i) onGrid = farSum(q[i], far[i]) && onGrid;
  if (!onGrid) {  // rare (queries off the field): one by one, as operator() does them
    for (int i = 0; i < 3; ++i) out[i] = (*this)(q[i]);
    return;
  }
  nearSums(q, out);
  for (int i = 0; i < 3; ++i) {
    out[i] += far[i];
    addChanges(q[i], out[i]);
  }
}

template <class Kernel>
double SplitSum<Kernel>::exact(const Vec2& q) const {
  double sum = 0.0;
  for (size_t j = 0; j < points_.size(); ++j) {
    sum += weights_[j] * kernel_.exact((points_[j] - q).squaredNorm());
  }
  for (size_t j = 0; j < addedPoints_.size(); ++j)
    sum += addedWeights_[j] * kernel_.exact((addedPoints_[j] - q).squaredNorm());
  return sum;
}

template <class Kernel>
void SplitSum<Kernel>::add(const Vec2& p, double w) {
  addedPoints_.push_back(p);
  addedWeights_.push_back(w);
}

template <class Kernel>
bool SplitSum<Kernel>::remove(const Vec2& p, double w) {
  for (size_t j = addedPoints_.size(); j-- > 0;) {
    if (addedPoints_[j] == p && addedWeights_[j] == w) {
      addedPoints_.erase(addedPoints_.begin() + static_cast<ptrdiff_t>(j));
      addedWeights_.erase(addedWeights_.begin() + static_cast<ptrdiff_t>(j));
      return true;
    }
  }
  // A removed point is moved to infinity rather than erased: its distance to any query is
  // infinite, so both the bins' cutoff test and the exact kernel (1/inf = 0) drop it, with no
  // branch in the hot loops and no offsets to shift.
  const Vec2 gone(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
  auto j = std::find_if(points_.begin(), points_.end(), [&](const Vec2& x) { return x == p; });
  while (j != points_.end() && weights_[static_cast<size_t>(j - points_.begin())] != w)
    j = std::find_if(j + 1, points_.end(), [&](const Vec2& x) { return x == p; });
  if (j == points_.end()) return false;
  *j = gone;
  const int ix = clampedCell((p.x() - binOrigin_.x()) / binSize_, binsX_);
  const int iy = clampedCell((p.y() - binOrigin_.y()) / binSize_, binsY_);
  const size_t bin = static_cast<size_t>(ix) * binsY_ + iy;
  for (uint32_t k = binStart_[bin]; k < binStart_[bin + 1]; ++k) {
    if (binnedPoints_[k] == p && binnedWeights_[k] == w) {
      binnedPoints_[k] = gone;
      break;
    }
  }
  removedPoints_.push_back(p);
  removedWeights_.push_back(w);
  return true;
}

template class SplitSum<InverseFourthKernel>;
template class SplitSum<InverseSlantKernel>;
template class SplitSum<SteppedKernel>;

}  // namespace uav::planner

#include "planner/cost/threat_density.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "planner/cost/split_sum.h"
#include "planner/parallel_for.h"

namespace uav::planner {
namespace {

constexpr size_t kExactUpTo = 64;  // threats; beyond, the near/far split
constexpr int kExact = 0, kNear = 1, kFar = 2;
/// The split's step runs from d = R to d = kStepEnd * R. A step spread over 2R rather than R
/// makes the far sum smoother near its sources: on the test fields its interpolation error fell
/// eightfold for the same grid.
constexpr double kStepEnd = 3.0;
/// How many threats the near part sums exactly, about: fewer make each evaluation cheaper and
/// the far grid (built once per field) finer. 16 keeps the split within 0.2 % of the exact sum.
constexpr double kNearThreats = 16.0;
/// From this many threats the far grid is summed by FFT convolution (SplitSum with the stepped
/// kernel), not node by node over every threat (O(nodes x threats): 12 s at 12,500 threats,
/// 60 ms of the 1,000-radar field's corridor graph). Below, the direct sums, as they always were
/// (the comparison's fields up to 785 radars stay bit for bit; its 1,000-radar field's J_fine
/// moves by at most 1.7e-9 relative, docs/performance.md).
constexpr size_t kFftFrom = 1000;

/// Everything below is a function of q = d^2, so that no square root is needed: for a radial
/// G(q), grad G = 2 G'(q) delta and Hess G = 2 G'(q) I + 4 G''(q) delta delta^T.
struct Radial {
  double value, d1, d2;  ///< G, dG/dq, d2G/dq2
};

/// The radar kernel g q^-2 and the SAM kernel c (q + dh^2)^-1/2.
Radial kernel(double gain, double height2, double q) {
  if (height2 < 0.0) {
    const double inv = 1.0 / q;
    const double v = gain * inv * inv;
    return {v, -2.0 * v * inv, 6.0 * v * inv * inv};
  }
  const double s = q + height2;
  const double v = gain / std::sqrt(s);
  const double inv = 1.0 / s;
  return {v, -0.5 * v * inv, 0.75 * v * inv * inv};
}

/// The C2 step in q from 0 (q <= R^2) to 1 (q >= (kStepEnd R)^2), smooth in the position too.
Radial step(double q, double r2) {
  const double width = (kStepEnd * kStepEnd - 1.0) * r2;
  const double t = (q - r2) / width;
  if (t <= 0.0) return {0.0, 0.0, 0.0};
  if (t >= 1.0) return {1.0, 0.0, 0.0};
  return {t * t * t * (10.0 - 15.0 * t + 6.0 * t * t), 30.0 * t * t * (1.0 - t) * (1.0 - t) / width,
          60.0 * t * (1.0 - t) * (1.0 - 2.0 * t) / (width * width)};
}

/// Catmull-Rom weights for the four nodes around a fraction t in [0, 1), with their first and
/// second derivatives.
void catmullRom(double t, double w[4], double dw[4], double ddw[4]) {
  const double t2 = t * t, t3 = t2 * t;
  w[0] = 0.5 * (-t3 + 2.0 * t2 - t);
  w[1] = 0.5 * (3.0 * t3 - 5.0 * t2 + 2.0);
  w[2] = 0.5 * (-3.0 * t3 + 4.0 * t2 + t);
  w[3] = 0.5 * (t3 - t2);
  dw[0] = 0.5 * (-3.0 * t2 + 4.0 * t - 1.0);
  dw[1] = 0.5 * (9.0 * t2 - 10.0 * t);
  dw[2] = 0.5 * (-9.0 * t2 + 8.0 * t + 1.0);
  dw[3] = 0.5 * (3.0 * t2 - 2.0 * t);
  ddw[0] = 0.5 * (-6.0 * t + 4.0);
  ddw[1] = 0.5 * (18.0 * t - 10.0);
  ddw[2] = 0.5 * (-18.0 * t + 8.0);
  ddw[3] = 0.5 * (6.0 * t - 2.0);
}

}  // namespace

ThreatDensity::ThreatDensity(const ThreatField& field, double samPieceKm) : samPiece_(samPieceKm) {
  for (const Radar& r : field.radars)
    if (r.gain > 0.0) sources_.push_back({r.position, r.gain, -1.0});
  for (const SamSite& s : field.sams) {
    const double gh = 3.0 / samPieceKm * s.gain * s.relativeHeight;
    if (gh > 0.0) sources_.push_back({s.position, gh, s.relativeHeight * s.relativeHeight});
  }
  if (sources_.size() > kExactUpTo) {
    double maxKill = 0.0;
    for (const Radar& r : field.radars) maxKill = std::max(maxKill, r.killRadius);
    Rect box = field.battlefield;
    for (const Source& s : sources_) {
      box.min = box.min.cwiseMin(s.position);
      box.max = box.max.cwiseMax(s.position);
    }
    const double area = std::max(box.width() * box.height(), 1e-12);
    const double perKm2 = static_cast<double>(sources_.size()) / area;
    const double extent = std::max(box.width(), box.height());
    // About kNearThreats threats within 3R; the own radar of a point near a kill circle always
    // near; the far grid at most about 800 x 800 nodes.
    split_ = std::max({std::sqrt(kNearThreats / (kStepEnd * kStepEnd * std::numbers::pi * perKm2)),
                       2.0 * maxKill, extent / 200.0});
    buildSplit(box);
  }
}

template <Derivatives Want, int Part>
void ThreatDensity::add(const Source& s, const Vec2& p, DensityValue& v) const {
  const Vec2 delta = p - s.position;
  const double q = delta.squaredNorm();
  Radial g = kernel(s.gain, s.height2, q);
  if constexpr (Part != kExact) {
    Radial w = step(q, split_ * split_);
    if constexpr (Part == kNear) w = {1.0 - w.value, -w.d1, -w.d2};
    g = {g.value * w.value, g.d1 * w.value + g.value * w.d1,
         g.d2 * w.value + 2.0 * g.d1 * w.d1 + g.value * w.d2};
  }
  (s.height2 < 0.0 ? v.radar : v.sam) += g.value;
  if constexpr (Want != Derivatives::None) v.gradient += (2.0 * g.d1) * delta;
  if constexpr (Want == Derivatives::Hessian) {
    const double h = 4.0 * g.d2;
    v.hessian(0, 0) += 2.0 * g.d1 + h * delta.x() * delta.x();
    v.hessian(0, 1) += h * delta.x() * delta.y();
    v.hessian(1, 1) += 2.0 * g.d1 + h * delta.y() * delta.y();
  }
}

void ThreatDensity::buildSplit(const Rect& box) {
  // Buckets of size R; each lists the sources within 3R of any of its points (the near part's
  // support), so a query visits one bucket.
  bucketOrigin_ = box.min;
  bucketNx_ = ceilCount(box.width() / split_, 0, 1 << 28) + 1;
  bucketNy_ = ceilCount(box.height() / split_, 0, 1 << 28) + 1;
  std::vector<std::vector<uint32_t>> buckets(static_cast<size_t>(bucketNx_) * bucketNy_);
  const double reach = kStepEnd * split_;
  for (uint32_t i = 0; i < sources_.size(); ++i) {
    const Vec2 q = (sources_[i].position - bucketOrigin_) / split_;
    const int r = ceilCount(kStepEnd, 0, 1 << 20) + 1;
    const int cx = floorClamped(q.x(), -(1 << 30), 1 << 30),
              cy = floorClamped(q.y(), -(1 << 30), 1 << 30);
    for (int y = std::max(cy - r, 0); y <= std::min(cy + r, bucketNy_ - 1); ++y) {
      for (int x = std::max(cx - r, 0); x <= std::min(cx + r, bucketNx_ - 1); ++x) {
        // Distance from the source to the bucket's square.
        const Vec2 lo = bucketOrigin_ + split_ * Vec2(x, y);
        const Vec2 nearest =
            sources_[i].position.cwiseMax(lo).cwiseMin(lo + Vec2::Constant(split_));
        if ((nearest - sources_[i].position).norm() < reach)
          buckets[static_cast<size_t>(y) * bucketNx_ + x].push_back(i);
      }
    }
  }
  // Each bucket's sources copied out in order, end to end: a query reads one contiguous run.
  bucketStart_.assign(buckets.size() + 1, 0);
  for (size_t b = 0; b < buckets.size(); ++b)
    bucketStart_[b + 1] = bucketStart_[b] + static_cast<uint32_t>(buckets[b].size());
  bucketSources_.clear();
  bucketSources_.reserve(bucketStart_.back());
  for (const std::vector<uint32_t>& bucket : buckets)
    for (uint32_t i : bucket) bucketSources_.push_back(sources_[i]);
  // The far sums on nodes spaced R / 4, two nodes beyond the box on every side.
  gridStep_ = split_ / 4.0;
  gridOrigin_ = box.min - Vec2::Constant(2.0 * gridStep_);
  gridNx_ = ceilCount(box.width() / gridStep_, 0, 1 << 28) + 5;
  gridNy_ = ceilCount(box.height() / gridStep_, 0, 1 << 28) + 5;
  farRadar_.assign(static_cast<size_t>(gridNx_) * gridNy_, 0.0);
  farSam_.assign(farRadar_.size(), 0.0);
  if (sources_.size() >= kFftFrom) {
    farByConvolution();
    return;
  }
  parallelFor(static_cast<size_t>(gridNy_), 0, [&](size_t y) {  // each node on its own
    for (int x = 0; x < gridNx_; ++x) {
      const Vec2 p = gridOrigin_ + gridStep_ * Vec2(x, static_cast<double>(y));
      DensityValue v;
      for (const Source& s : sources_) add<Derivatives::None, kFar>(s, p, v);
      farRadar_[y * gridNx_ + x] = v.radar;
      farSam_[y * gridNx_ + x] = v.sam;
    }
  });
}

void ThreatDensity::farByConvolution() {
  // One convolution for the radars, one per distinct SAM height (the kernel depends on it).
  const Rect nodes{gridOrigin_, gridOrigin_ + gridStep_ * Vec2(gridNx_ - 1, gridNy_ - 1)};
  SplitGrid grid;
  grid.smoothing = split_;
  grid.spacingOverSmoothing = 0.25;
  std::map<double, std::pair<std::vector<Vec2>, std::vector<double>>> groups;  // height2 -> sources
  for (const Source& s : sources_) {
    auto& g = groups[s.height2];
    g.first.push_back(s.position);
    g.second.push_back(s.gain);
  }
  for (auto& [height2, g] : groups) {
    SteppedKernel k;
    k.r = split_;
    k.height = height2 < 0.0 ? -1.0 : std::sqrt(height2);
    const SplitSum<SteppedKernel> far(k, std::move(g.first), std::move(g.second), nodes, grid);
    std::vector<double>& out = height2 < 0.0 ? farRadar_ : farSam_;
    parallelFor(static_cast<size_t>(gridNy_), 0, [&](size_t y) {
      for (int x = 0; x < gridNx_; ++x) {
        const Vec2 p = gridOrigin_ + gridStep_ * Vec2(x, static_cast<double>(y));
        double v = 0.0;
        if (!far.farPart(p, v)) v = 0.0;  // cannot happen: the grid covers `nodes`
        out[y * gridNx_ + x] += v;
      }
    });
  }
}

void ThreatDensity::addFar(const Vec2& p, Derivatives want, DensityValue& v) const {
  const Vec2 q = (p - gridOrigin_) / gridStep_;
  // Points off the grid take its border values (the far sum varies slowly there).
  const double qx = std::clamp(q.x(), 1.0, gridNx_ - 3.0 - 1e-9);
  const double qy = std::clamp(q.y(), 1.0, gridNy_ - 3.0 - 1e-9);
  const int ix = static_cast<int>(qx), iy = static_cast<int>(qy);
  double wx[4], dwx[4], ddwx[4], wy[4], dwy[4], ddwy[4];
  catmullRom(qx - ix, wx, dwx, ddwx);
  catmullRom(qy - iy, wy, dwy, ddwy);
  double radar = 0.0, sam = 0.0, gx = 0.0, gy = 0.0, hxx = 0.0, hxy = 0.0, hyy = 0.0;
  for (int j = 0; j < 4; ++j) {
    const size_t row = static_cast<size_t>(iy - 1 + j) * gridNx_ + (ix - 1);
    double rr = 0.0, rs = 0.0, rd = 0.0, rdd = 0.0;
    for (int i = 0; i < 4; ++i) {
      const double a = farRadar_[row + i], b = farSam_[row + i];
      rr += wx[i] * a;
      rs += wx[i] * b;
      if (want != Derivatives::None) {
        rd += dwx[i] * (a + b);
        rdd += ddwx[i] * (a + b);
      }
    }
    radar += wy[j] * rr;
    sam += wy[j] * rs;
    if (want != Derivatives::None) {
      gx += wy[j] * rd;
      gy += dwy[j] * (rr + rs);
      hxx += wy[j] * rdd;
      hxy += dwy[j] * rd;
      hyy += ddwy[j] * (rr + rs);
    }
  }
  v.radar += radar;
  v.sam += sam;
  if (want == Derivatives::None) return;
  const double inX = q.x() >= 1.0 && q.x() <= gridNx_ - 3.0 ? 1.0 : 0.0;
  const double inY = q.y() >= 1.0 && q.y() <= gridNy_ - 3.0 ? 1.0 : 0.0;
  const double h = gridStep_, h2 = h * h;
  v.gradient += Vec2(inX * gx / h, inY * gy / h);
  if (want == Derivatives::Hessian) {
    v.hessian(0, 0) += inX * hxx / h2;
    v.hessian(0, 1) += inX * inY * hxy / h2;
    v.hessian(1, 1) += inY * hyy / h2;
  }
}

template <Derivatives Want>
DensityValue ThreatDensity::exact(const Vec2& p) const {
  DensityValue v;
  for (const Source& s : sources_) add<Want, kExact>(s, p, v);
  v.hessian(1, 0) = v.hessian(0, 1);
  return v;
}

template <Derivatives Want>
DensityValue ThreatDensity::split(const Vec2& p) const {
  DensityValue v;
  const Vec2 q = (p - bucketOrigin_) / split_;
  const int bx = clampedCell(q.x(), bucketNx_);
  const int by = clampedCell(q.y(), bucketNy_);
  const double reach2 = kStepEnd * kStepEnd * split_ * split_;
  const size_t bucket = static_cast<size_t>(by) * bucketNx_ + bx;
  for (uint32_t i = bucketStart_[bucket]; i < bucketStart_[bucket + 1]; ++i) {
    const Source& s = bucketSources_[i];
    if ((p - s.position).squaredNorm() >= reach2) continue;
    add<Want, kNear>(s, p, v);
  }
  addFar(p, Want, v);
  v.hessian(1, 0) = v.hessian(0, 1);
  return v;
}

DensityValue ThreatDensity::exactAt(const Vec2& p, Derivatives want) const {
  switch (want) {
    case Derivatives::None:
      return exact<Derivatives::None>(p);
    case Derivatives::Gradient:
      return exact<Derivatives::Gradient>(p);
    case Derivatives::Hessian:
      break;
  }
  return exact<Derivatives::Hessian>(p);
}

DensityValue ThreatDensity::at(const Vec2& p, Derivatives want) const {
  if (split_ <= 0.0) return exactAt(p, want);
  switch (want) {
    case Derivatives::None:
      return split<Derivatives::None>(p);
    case Derivatives::Gradient:
      return split<Derivatives::Gradient>(p);
    case Derivatives::Hessian:
      break;
  }
  return split<Derivatives::Hessian>(p);
}

CostParts ThreatDensity::segment(const Vec2& a, const Vec2& b, double pieceKm) const {
  CostParts c;
  const Vec2 ab = b - a;
  c.fuel = ab.norm();
  if (c.fuel <= 0.0) return c;
  const int pieces = ceilCount(c.fuel / std::max(pieceKm, 1e-12), 1, 1 << 30);
  const double each = c.fuel / pieces;
  for (int i = 0; i < pieces; ++i) {
    for (int q = 0; q < 3; ++q) {
      const double t = (i + kGaussNodes[q]) / pieces;
      const DensityValue v = at(a + t * ab);
      c.radar += kGaussWeights[q] * each * v.radar;
      c.sam += kGaussWeights[q] * each * v.sam;
    }
  }
  return c;
}

CostParts ThreatDensity::polyline(const Polyline& line, double pieceKm) const {
  CostParts c;
  for (size_t i = 1; i < line.size(); ++i) c += segment(line[i - 1], line[i], pieceKm);
  return c;
}

}  // namespace uav::planner

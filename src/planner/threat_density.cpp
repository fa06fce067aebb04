#include "planner/threat_density.h"

#include <algorithm>
#include <cmath>

namespace uav::planner {
namespace {

constexpr size_t kExactUpTo = 64;  // threats; beyond, the near/far split
constexpr int kExact = 0, kNear = 1, kFar = 2;

/// The C2 step from 0 (d <= R) to 1 (d >= 3R) and its first and second derivatives in d. A step
/// spread over 2R rather than R makes the far sum smoother near its sources: on the test fields
/// its interpolation error fell eightfold for the same grid.
constexpr double kStepEnd = 3.0;  // the step ends at kStepEnd * R
void step(double d, double r, double& s, double& ds, double& dds) {
  const double width = (kStepEnd - 1.0) * r;
  const double t = (d - r) / width;
  if (t <= 0.0) {
    s = ds = dds = 0.0;
  } else if (t >= 1.0) {
    s = 1.0;
    ds = dds = 0.0;
  } else {
    s = t * t * t * (10.0 - 15.0 * t + 6.0 * t * t);
    ds = 30.0 * t * t * (1.0 - t) * (1.0 - t) / width;
    dds = 60.0 * t * (1.0 - t) * (1.0 - 2.0 * t) / (width * width);
  }
}

/// Catmull-Rom weights for the four nodes around a fraction t in [0, 1), and their first and
/// second derivatives.
void catmullRom(double t, double w[4], double dw[4], double ddw[4]) {
  ddw[0] = 0.5 * (-6.0 * t + 4.0);
  ddw[1] = 0.5 * (18.0 * t - 10.0);
  ddw[2] = 0.5 * (-18.0 * t + 8.0);
  ddw[3] = 0.5 * (6.0 * t - 2.0);
  const double t2 = t * t, t3 = t2 * t;
  w[0] = 0.5 * (-t3 + 2.0 * t2 - t);
  w[1] = 0.5 * (3.0 * t3 - 5.0 * t2 + 2.0);
  w[2] = 0.5 * (-3.0 * t3 + 4.0 * t2 + t);
  w[3] = 0.5 * (t3 - t2);
  dw[0] = 0.5 * (-3.0 * t2 + 4.0 * t - 1.0);
  dw[1] = 0.5 * (9.0 * t2 - 10.0 * t);
  dw[2] = 0.5 * (-9.0 * t2 + 8.0 * t + 1.0);
  dw[3] = 0.5 * (3.0 * t2 - 2.0 * t);
}

}  // namespace

ThreatDensity::ThreatDensity(const ThreatField& field, double samPieceKm)
    : samPiece_(samPieceKm) {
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
    // About 32 threats within 3R; the own radar of a point near a kill circle always near.
    split_ = std::max({std::sqrt(32.0 / (kStepEnd * kStepEnd * M_PI * perKm2)), 1.5 * maxKill,
                       extent / 48.0});
    buildSplit(box);
  }
}

template <Derivatives Want, int Part>
void ThreatDensity::add(const Source& s, const Vec2& p, DensityValue& v) const {
  const double dx = p.x() - s.position.x(), dy = p.y() - s.position.y();
  const double d2 = dx * dx + dy * dy;
  // The kernel K(d) and, in terms of d2, f = K'(d) / d and h = (K''(d) - K'(d) / d) / d^2, so
  // that grad K = f delta and Hess K = f I + h delta delta^T.
  double value, f = 0.0, h = 0.0;
  if (s.height2 < 0.0) {
    const double inv2 = 1.0 / d2;
    value = s.gain * inv2 * inv2;  // g d^-4
    if constexpr (Want != Derivatives::None) f = -4.0 * value * inv2;  // K' / d = -4 g d^-6
    if constexpr (Want == Derivatives::Hessian) h = 24.0 * value * inv2 * inv2;
  } else {
    const double slant2 = d2 + s.height2;
    value = s.gain / std::sqrt(slant2);  // c (d^2 + dh^2)^-1/2
    if constexpr (Want != Derivatives::None) f = -value / slant2;  // -c (d^2 + dh^2)^-3/2
    if constexpr (Want == Derivatives::Hessian) h = 3.0 * value / (slant2 * slant2);
  }
  if constexpr (Part != kExact) {
    // K w(d): grad = (w f + K w' / d) delta; Hess = (w f + K w'/d) I
    //   + (w h + 2 f w' / d + K (w'' - w'/d) / d^2) delta delta^T.
    const double d = std::sqrt(d2);
    double w, dw, ddw;
    step(d, split_, w, dw, ddw);
    if constexpr (Part == kNear) {
      w = 1.0 - w;
      dw = -dw;
      ddw = -ddw;
    }
    if constexpr (Want != Derivatives::None) {
      const double inv = d > 0.0 ? 1.0 / d : 0.0;
      if constexpr (Want == Derivatives::Hessian)
        h = w * h + 2.0 * f * dw * inv + value * (ddw - dw * inv) * inv * inv;
      f = w * f + value * dw * inv;
    }
    value *= w;
  }
  (s.height2 < 0.0 ? v.radar : v.sam) += value;
  if constexpr (Want != Derivatives::None) {
    v.gradient.x() += f * dx;
    v.gradient.y() += f * dy;
  }
  if constexpr (Want == Derivatives::Hessian) {
    v.hessian(0, 0) += f + h * dx * dx;
    v.hessian(0, 1) += h * dx * dy;
    v.hessian(1, 1) += f + h * dy * dy;
  }
}

void ThreatDensity::buildSplit(const Rect& box) {
  // Buckets of size R over the sources, for the near part (support 3R: three buckets each way).
  bucketOrigin_ = box.min;
  bucketNx_ = std::max(1, static_cast<int>(std::ceil(box.width() / split_)) + 1);
  bucketNy_ = std::max(1, static_cast<int>(std::ceil(box.height() / split_)) + 1);
  buckets_.assign(static_cast<size_t>(bucketNx_) * bucketNy_, {});
  for (uint32_t i = 0; i < sources_.size(); ++i) {
    const Vec2 q = (sources_[i].position - bucketOrigin_) / split_;
    const int x = std::clamp(static_cast<int>(q.x()), 0, bucketNx_ - 1);
    const int y = std::clamp(static_cast<int>(q.y()), 0, bucketNy_ - 1);
    buckets_[static_cast<size_t>(y) * bucketNx_ + x].push_back(i);
  }
  // The far sums on nodes spaced R / 4, two nodes beyond the box on every side.
  gridStep_ = split_ / 4.0;
  gridOrigin_ = box.min - Vec2::Constant(2.0 * gridStep_);
  gridNx_ = static_cast<int>(std::ceil(box.width() / gridStep_)) + 5;
  gridNy_ = static_cast<int>(std::ceil(box.height() / gridStep_)) + 5;
  farRadar_.assign(static_cast<size_t>(gridNx_) * gridNy_, 0.0);
  farSam_.assign(farRadar_.size(), 0.0);
  for (int y = 0; y < gridNy_; ++y) {
    for (int x = 0; x < gridNx_; ++x) {
      const Vec2 p = gridOrigin_ + gridStep_ * Vec2(x, y);
      DensityValue v;
      for (const Source& s : sources_) add<Derivatives::None, kFar>(s, p, v);
      farRadar_[static_cast<size_t>(y) * gridNx_ + x] = v.radar;
      farSam_[static_cast<size_t>(y) * gridNx_ + x] = v.sam;
    }
  }
}

double ThreatDensity::farAt(const Vec2& p, int which, Derivatives want, DensityValue& v) const {
  const std::vector<double>& grid = which == 0 ? farRadar_ : farSam_;
  const Vec2 q = (p - gridOrigin_) / gridStep_;
  // Points off the grid take its border values (the far sum varies slowly there).
  const double qx = std::clamp(q.x(), 1.0, gridNx_ - 3.0 - 1e-9);
  const double qy = std::clamp(q.y(), 1.0, gridNy_ - 3.0 - 1e-9);
  const int ix = static_cast<int>(qx), iy = static_cast<int>(qy);
  double wx[4], dwx[4], ddwx[4], wy[4], dwy[4], ddwy[4];
  catmullRom(qx - ix, wx, dwx, ddwx);
  catmullRom(qy - iy, wy, dwy, ddwy);
  double value = 0.0, gx = 0.0, gy = 0.0, hxx = 0.0, hxy = 0.0, hyy = 0.0;
  for (int j = 0; j < 4; ++j) {
    const double* row = &grid[static_cast<size_t>(iy - 1 + j) * gridNx_ + (ix - 1)];
    double rv = 0.0, rd = 0.0, rdd = 0.0;
    for (int i = 0; i < 4; ++i) {
      rv += wx[i] * row[i];
      rd += dwx[i] * row[i];
      rdd += ddwx[i] * row[i];
    }
    value += wy[j] * rv;
    gx += wy[j] * rd;
    gy += dwy[j] * rv;
    hxx += wy[j] * rdd;
    hxy += dwy[j] * rd;
    hyy += ddwy[j] * rv;
  }
  if (want != Derivatives::None) {
    const double inX = q.x() >= 1.0 && q.x() <= gridNx_ - 3.0 ? 1.0 : 0.0;
    const double inY = q.y() >= 1.0 && q.y() <= gridNy_ - 3.0 ? 1.0 : 0.0;
    const double h = gridStep_;
    v.gradient += Vec2(inX * gx / h, inY * gy / h);
    if (want == Derivatives::Hessian) {
      Eigen::Matrix2d m;
      m << inX * hxx / (h * h), inX * inY * hxy / (h * h), inX * inY * hxy / (h * h),
          inY * hyy / (h * h);
      v.hessian += m;
    }
  }
  return value;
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
  const int bx = static_cast<int>(std::floor(q.x())), by = static_cast<int>(std::floor(q.y()));
  const double reach2 = kStepEnd * kStepEnd * split_ * split_;
  for (int y = std::max(by - 3, 0); y <= std::min(by + 3, bucketNy_ - 1); ++y) {
    for (int x = std::max(bx - 3, 0); x <= std::min(bx + 3, bucketNx_ - 1); ++x) {
      for (uint32_t i : buckets_[static_cast<size_t>(y) * bucketNx_ + x]) {
        if ((p - sources_[i].position).squaredNorm() >= reach2) continue;
        add<Want, kNear>(sources_[i], p, v);
      }
    }
  }
  v.hessian(1, 0) = v.hessian(0, 1);
  v.radar += farAt(p, 0, Want, v);
  v.sam += farAt(p, 1, Want, v);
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
  const int pieces = std::max(1, static_cast<int>(std::ceil(c.fuel / std::max(pieceKm, 1e-12))));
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

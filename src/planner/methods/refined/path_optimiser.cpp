#include "planner/methods/refined/path_optimiser.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace uav::planner {
namespace {

using Mat2 = Eigen::Matrix2d;

/// A radar near one segment: the only ones whose kill-zone band the segment can meet this round.
struct NearRadar {
  Vec2 centre;
  double radius;
  double stiffness;  ///< of the penalty in the band outside this circle
};

/// The Hessian of F over the normal displacements: tridiagonal, because each segment's cost
/// depends on its two end vertices only.
struct Tridiagonal {
  std::vector<double> diag;  ///< H[i][i]
  std::vector<double> off;   ///< H[i][i + 1]
};

/// F(s) = sum over segments of L * (3-point Gauss mean of (1 - k) + k rho) + penalties, where the
/// interior vertices are base[i] + s[i] * normal[i] and the ends are fixed: each vertex moves
/// along its own normal (the string method). Points may slide along a path without changing
/// it; fixing their tangential position removes those null directions, and the resampling
/// between rounds moves them along the path.
class StringObjective {
 public:
  StringObjective(const ThreatDensity& density, const Rect& rect, Polyline base,
                  std::vector<Vec2> normals, std::vector<std::vector<NearRadar>> near, double k,
                  double margin, double wallStiffness)
      : density_(density),
        rect_(rect),
        base_(std::move(base)),
        normals_(std::move(normals)),
        near_(std::move(near)),
        k_(k),
        margin_(margin),
        wall_(wallStiffness) {}

  size_t unknowns() const { return base_.size() - 2; }

  /// For each unknown, how far its vertex may move in one step: half the clearance of its two
  /// segments from the nearest kill zone's penalty band and of the vertex from the walls' band
  /// (a band is invisible to the quadratic model until a step lands in it; a segment, not its
  /// ends, is what meets a circle), at least a tenth of the band, at most `cap`.
  void stepRoom(const std::vector<double>& s, double cap, std::vector<double>& room) const {
    const Polyline p = points(s);
    // A band the segment is in already is in the model (its Gauss-Newton curvature): only the
    // bands not yet entered bound the step.
    std::vector<double> segmentClear(near_.size(), INFINITY);
    for (size_t i = 0; i < near_.size(); ++i) {
      for (const NearRadar& r : near_[i]) {
        const double clear = distancePointSegment(p[i], p[i + 1], r.centre) - r.radius - margin_;
        if (clear > 0.0) segmentClear[i] = std::min(segmentClear[i], clear);
      }
    }
    room.assign(unknowns(), cap);
    for (size_t i = 1; i + 1 < p.size(); ++i) {
      // The battlefield's walls have a band too: a route along the border starts in it.
      double wall = std::min({p[i].x() - rect_.min.x(), rect_.max.x() - p[i].x(),
                              p[i].y() - rect_.min.y(), rect_.max.y() - p[i].y()}) -
                    margin_;
      if (wall <= 0.0) wall = INFINITY;  // in the walls' band: in the model already
      const double clear = std::min({segmentClear[i - 1], segmentClear[i], wall});
      room[i - 1] = std::clamp(0.5 * clear, 0.1 * margin_, cap);
    }
  }

  Polyline points(const std::vector<double>& s) const {
    Polyline p = base_;
    for (size_t i = 1; i + 1 < p.size(); ++i) p[i] += s[i - 1] * normals_[i];
    return p;
  }

  /// F at s; with `grad` and `hess` also its gradient and (Gauss-Newton for the penalties)
  /// Hessian over s.
  double evaluate(const std::vector<double>& s, std::vector<double>* grad,
                  Tridiagonal* hess) const {
    const Polyline p = points(s);
    const size_t n = p.size() - 1;  // segments
    const bool derivs = grad != nullptr;
    std::vector<Vec2> g(n + 1, Vec2::Zero());
    std::vector<Mat2> hd(n + 1, Mat2::Zero()), ho(n, Mat2::Zero());  // diagonal, (i, i+1) blocks
    double f = 0.0;
    for (size_t i = 0; i < n; ++i)
      f += segment(p[i], p[i + 1], near_[i], derivs, g[i], g[i + 1], hd[i], hd[i + 1], ho[i]);
    for (size_t i = 1; i < n; ++i) f += outside(p[i], derivs, g[i], hd[i]);
    if (!derivs) return f;
    grad->assign(n - 1, 0.0);
    hess->diag.assign(n - 1, 0.0);
    hess->off.assign(n - 1, 0.0);
    for (size_t i = 1; i < n; ++i) {
      const Vec2& ni = normals_[i];
      (*grad)[i - 1] = g[i].dot(ni);
      hess->diag[i - 1] = ni.dot(hd[i] * ni);
      if (i + 1 < n) hess->off[i - 1] = ni.dot(ho[i] * normals_[i + 1]);
    }
    return f;
  }

 private:
  /// One segment's cost, and when asked its gradient and Hessian blocks with respect to its ends.
  double segment(const Vec2& a, const Vec2& b, const std::vector<NearRadar>& near, bool derivs,
                 Vec2& ga, Vec2& gb, Mat2& haa, Mat2& hbb, Mat2& hab) const {
    const Vec2 d = b - a;
    const double len = d.norm();
    double f = 0.0;
    if (len > 0.0) {
      // E = L S, S = sum_q w_q c(p_q), c = (1 - k) + k rho, p_q = a + t_q d.
      double S = k_ > 0.0 ? 0.0 : 1.0;
      Vec2 A = Vec2::Zero(), B = Vec2::Zero();  // dS/da, dS/db
      Mat2 Haa = Mat2::Zero(), Hbb = Mat2::Zero(), Hab = Mat2::Zero();
      for (int q = 0; q < 3 && k_ > 0.0; ++q) {  // at k = 0 J is the length alone
        const double t = kGaussNodes[q], w = kGaussWeights[q];
        const DensityValue v =
            density_.at(a + t * d, derivs ? Derivatives::Hessian : Derivatives::None);
        S += w * ((1.0 - k_) + k_ * v.threat());
        if (!derivs) continue;
        const Vec2 gc = k_ * v.gradient;
        const Mat2 hc = k_ * v.hessian;
        A += w * (1.0 - t) * gc;
        B += w * t * gc;
        Haa += w * (1.0 - t) * (1.0 - t) * hc;
        Hbb += w * t * t * hc;
        Hab += w * (1.0 - t) * t * hc;
      }
      f += len * S;
      if (derivs) {
        const Vec2 u = d / len;
        const Mat2 P = (Mat2::Identity() - u * u.transpose()) / len;  // du/db
        ga += -S * u + len * A;
        gb += S * u + len * B;
        haa += S * P - u * A.transpose() - A * u.transpose() + len * Haa;
        hbb += S * P + u * B.transpose() + B * u.transpose() + len * Hbb;
        hab += -S * P - u * B.transpose() + A * u.transpose() + len * Hab;
      }
    }
    // Kill zones: a quadratic penalty once the segment comes within the band of a circle.
    const double len2 = d.squaredNorm();
    for (const NearRadar& r : near) {
      const double t = len2 > 0.0 ? std::clamp((r.centre - a).dot(d) / len2, 0.0, 1.0) : 0.0;
      const Vec2 off = a + t * d - r.centre;
      const double dist = off.norm();
      const double e = margin_ - (dist - r.radius);
      if (e <= 0.0 || dist <= 0.0) continue;
      f += r.stiffness * e * e;
      if (!derivs) continue;
      const Vec2 nc = off / dist;  // d(dist)/d(closest point)
      ga += (-2.0 * r.stiffness * e * (1.0 - t)) * nc;
      gb += (-2.0 * r.stiffness * e * t) * nc;
      const Mat2 nn = 2.0 * r.stiffness * nc * nc.transpose();  // Gauss-Newton
      haa += (1.0 - t) * (1.0 - t) * nn;
      hbb += t * t * nn;
      hab += (1.0 - t) * t * nn;
    }
    return f;
  }

  /// The battlefield's walls: the same band penalty, inside the border, so that the optimum of a
  /// path pressed against the border (k near 1 seeks the field's edges) stays in the field.
  double outside(const Vec2& p, bool derivs, Vec2& g, Mat2& h) const {
    const Vec2 lo = (rect_.min + Vec2::Constant(margin_) - p).cwiseMax(0.0);
    const Vec2 hi = (p - rect_.max + Vec2::Constant(margin_)).cwiseMax(0.0);
    const Vec2 e = hi - lo;  // signed depth into the band along each axis
    if (e.isZero()) return 0.0;
    if (derivs) {
      g += 2.0 * wall_ * e;
      if (e.x() != 0.0) h(0, 0) += 2.0 * wall_;
      if (e.y() != 0.0) h(1, 1) += 2.0 * wall_;
    }
    return wall_ * e.squaredNorm();
  }

  const ThreatDensity& density_;
  Rect rect_;
  Polyline base_;
  std::vector<Vec2> normals_;
  std::vector<std::vector<NearRadar>> near_;
  double k_, margin_, wall_;
};

/// Solves (H + lambda * max(|H_ii|, floor)) x = -g by the Thomas algorithm, modified where the
/// matrix is not positive definite. Near a radar the threat density curves up along the radius
/// but down across it (the Hessian of d^-4 has eigenvalues +20 and -4 times d^-6), so in a dense
/// field H is indefinite, and a plain Newton step can climb. A pivot that is not safely positive
/// is replaced by its magnitude (at least a tenth of its row's size), the idea of Gill and
/// Murray's modified Cholesky: the step is then always a descent direction, close to Newton's
/// where H is convex, and lambda only has to grow when the quadratic model overshoots.
void solveDamped(const Tridiagonal& h, const std::vector<double>& g, double lambda, double floor,
                 std::vector<double>& x) {
  const size_t n = g.size();
  std::vector<double> c(n, 0.0), d(n, 0.0);
  double prevC = 0.0, prevD = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double lower = i > 0 ? h.off[i - 1] : 0.0;
    const double upper = i + 1 < n ? h.off[i] : 0.0;
    const double diag = h.diag[i] + lambda * std::max(std::abs(h.diag[i]), floor);
    double pivot = diag - lower * prevC;
    const double least =
        std::max(0.1 * (std::abs(h.diag[i]) + std::abs(lower) + std::abs(upper)), floor);
    if (pivot < least) pivot = std::max(std::abs(pivot), least);
    c[i] = upper / pivot;
    d[i] = (-g[i] - lower * prevD) / pivot;
    prevC = c[i];
    prevD = d[i];
  }
  x.assign(n, 0.0);
  for (size_t i = n; i-- > 0;) x[i] = d[i] - (i + 1 < n ? c[i] * x[i + 1] : 0.0);
}

/// Drops interior vertices closer than `minSpacing` to the last kept one (the goal stays). Two
/// neighbours' normal lines can cross near a tight turn, and Newton steps may bring both
/// vertices close to the crossing: a stub of a segment with a sharp corner, costing nothing.
Polyline dropCrowdedVertices(const Polyline& path, double minSpacing) {
  Polyline out{path.front()};
  for (size_t i = 1; i + 1 < path.size(); ++i)
    if ((path[i] - out.back()).norm() >= minSpacing) out.push_back(path[i]);
  if (out.size() > 1 && (path.back() - out.back()).norm() < minSpacing) out.pop_back();
  out.push_back(path.back());
  return out;
}

}  // namespace

Polyline resample(const Polyline& path, size_t segments) {
  if (path.size() < 2 || segments == 0) return path;
  std::vector<double> cum(path.size(), 0.0);
  for (size_t i = 1; i < path.size(); ++i) cum[i] = cum[i - 1] + (path[i] - path[i - 1]).norm();
  const double total = cum.back();
  if (total <= 0.0) return {path.front(), path.back()};
  Polyline out{path.front()};
  size_t seg = 1;
  for (size_t j = 1; j < segments; ++j) {
    const double s = total * static_cast<double>(j) / static_cast<double>(segments);
    while (seg + 1 < path.size() && cum[seg] < s) ++seg;
    const double len = cum[seg] - cum[seg - 1];
    const double t = len > 0.0 ? (s - cum[seg - 1]) / len : 0.0;
    out.push_back(path[seg - 1] + t * (path[seg] - path[seg - 1]));
  }
  out.push_back(path.back());
  return out;
}

PathOptimiser::PathOptimiser(const ThreatField& field, const ThreatDensity& density,
                             const ThreatIndex& lethal)
    : field_(field), density_(density), lethal_(lethal) {}

double PathOptimiser::objective(const Polyline& path, double k) const {
  if (k <= 0.0) return polylineLength(path);
  double f = 0.0;
  for (size_t i = 1; i < path.size(); ++i) {
    const Vec2 a = path[i - 1], d = path[i] - path[i - 1];
    double mean = 0.0;
    for (int q = 0; q < 3; ++q)
      mean += kGaussWeights[q] * ((1.0 - k) + k * density_.at(a + kGaussNodes[q] * d).threat());
    f += d.norm() * mean;
  }
  return f;
}

bool PathOptimiser::safe(const Polyline& path) const {
  return flyable(field_.battlefield, lethal_, path);
}

OptimiserResult PathOptimiser::optimise(const Polyline& input,
                                        const OptimiserSettings& settings) const {
  OptimiserResult best{input, objective(input, settings.k), 0, false};
  if (input.size() < 2) return best;
  const double k = settings.k;
  const double margin = settings.marginKm;
  // A vertex of a path wrapped round a circle is pulled inwards by about the cost per km there
  // (the tension) times its turn; a stiffness of 10 x that cost per km over the band width holds
  // the violation of the band to a few thousandths of it, and no stiffer, so that the problem
  // stays well conditioned.
  auto bandStiffness = [&](const Radar& r) {
    const double boundary = r.killRadius > 0.0 ? r.gain / std::pow(r.killRadius, 4) : 0.0;
    return 10.0 * ((1.0 - k) + k * std::min(boundary, 1e6)) / margin;
  };
  // The walls push against the path's tension: its mean cost per km (its largest, next to a
  // radar, would make the walls needlessly stiff).
  double pathCost = 0.0;
  for (const Vec2& p : input) pathCost += (1.0 - k) + k * density_.at(p).threat();
  pathCost = std::max(pathCost / static_cast<double>(input.size()), 1e-3);
  const double wallStiffness = 10.0 * pathCost / margin;

  Polyline current = input;
  for (size_t points : settings.roundPoints) {
    const double length = polylineLength(current);
    if (length <= 0.0) break;
    const size_t segments = std::max<size_t>(points, 2);
    const Polyline base = resample(current, segments);
    // Radars a segment could reach this round: within a generous reach of where it starts.
    const double reach = std::max(3.0 * length / static_cast<double>(segments),
                                  0.05 * field_.battlefield.diagonal());
    std::vector<std::vector<NearRadar>> near(segments);
    for (size_t i = 0; i < segments; ++i) {
      for (const Radar& r : field_.radars) {
        if (r.killRadius > 0.0 &&
            distancePointSegment(base[i], base[i + 1], r.position) - r.killRadius < reach)
          near[i].push_back({r.position, r.killRadius, bandStiffness(r)});
      }
    }
    // Each interior vertex moves along the normal of the chord of its two neighbours.
    std::vector<Vec2> normals(segments + 1, Vec2::Zero());
    for (size_t i = 1; i < segments; ++i) {
      const Vec2 chord = base[i + 1] - base[i - 1];
      const double len = chord.norm();
      normals[i] = len > 0.0 ? Vec2(-chord.y() / len, chord.x() / len) : Vec2(0.0, 1.0);
    }
    const StringObjective objectiveFn(density_, field_.battlefield, base, normals, std::move(near),
                                      k, margin, wallStiffness);
    // Levenberg-Marquardt: Newton steps on the tridiagonal Hessian, damped until they descend.
    // A step is capped at half the segment length, so a vertex cannot jump over its neighbours.
    std::vector<double> s(objectiveFn.unknowns(), 0.0), grad, step, trial, trialGrad, room;
    Tridiagonal hess, trialHess;
    const double cap = 0.5 * length / static_cast<double>(segments);
    double lambda = 1e-3;
    double f = objectiveFn.evaluate(s, &grad, &hess);
    for (int it = 0; it < settings.iterationsPerRound && !s.empty(); ++it) {
      ++best.iterations;
      double floor = 0.0;
      for (double d : hess.diag) floor = std::max(floor, std::abs(d));
      floor = std::max(floor * 1e-9, 1e-300);
      bool accepted = false;
      double fTrial = f;
      for (int tries = 0; tries < 30 && !accepted; ++tries) {
        {
          solveDamped(hess, grad, lambda, floor, step);
          // Each vertex within its room: near a kill zone small steps, far from one large.
          if (tries == 0) objectiveFn.stepRoom(s, cap, room);
          trial = s;
          for (size_t i = 0; i < s.size(); ++i) trial[i] += std::clamp(step[i], -room[i], room[i]);
          // With the derivatives at once: most trials are accepted, and then they serve the
          // next step.
          fTrial = objectiveFn.evaluate(trial, &trialGrad, &trialHess);
          accepted = fTrial < f;
        }
        if (!accepted) lambda *= 8.0;
      }
      if (!accepted) break;  // no damped step descends: a minimum, to rounding
      lambda = std::max(lambda / 4.0, 1e-12);
      const double decrease = f - fTrial;
      s.swap(trial);
      grad.swap(trialGrad);
      std::swap(hess, trialHess);
      f = fTrial;
      // Stop at a relative change of F below 1e-9: far below what any comparison can see.
      if (decrease < 1e-9 * std::abs(f)) break;
    }
    // Clamped into the field: the band keeps points inside, this only removes rounding.
    const Rect& rect = field_.battlefield;
    Polyline next = objectiveFn.points(s);
    for (Vec2& p : next) p = p.cwiseMax(rect.min).cwiseMin(rect.max);
    const Polyline thinned =
        dropCrowdedVertices(next, 0.25 * length / static_cast<double>(segments));
    current = safe(thinned) ? thinned : next;
    const double j = objective(current, k);
    if (j < best.objective && safe(current)) best = {current, j, best.iterations, true};
  }
  return best;
}

}  // namespace uav::planner

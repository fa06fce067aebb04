#pragma once
/// A smooth function of one variable on [0, end], tabulated once as piecewise cubic Hermite
/// polynomials (value and slope matched at every node), for the hot loops of the split sums:
/// one table lookup and three multiply-adds instead of an exp or an erfc per threat and point.
/// The error on a step s is at most s^4 / 384 max |f''''|, so a table states its own bound.
#ifdef __SSE2__
#include <emmintrin.h>  // in every x86-64; elsewhere the kernels take one term at a time
#endif

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace uav::planner {

class CubicTable {
 public:
  /// f and its derivative df on [0, end], `perUnit` intervals per unit of x. Beyond `end` the
  /// table gives 0: the functions tabulated here (the short-range kernels' decay factors) are
  /// below 1e-16 there.
  template <class F, class DF>
  CubicTable(F f, DF df, double end, int perUnit) : perUnit_(perUnit) {
    const int n = static_cast<int>(std::ceil(end * perUnit));
    end_ = static_cast<double>(n) / perUnit;
    const double s = 1.0 / perUnit;
    coefficients_.resize(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
      const double x0 = i * s, x1 = (i + 1) * s;
      const double y0 = f(x0), y1 = f(x1), m0 = df(x0) * s, m1 = df(x1) * s;
      // p(t) = y0 + m0 t + (3 (y1 - y0) - 2 m0 - m1) t^2 + (2 (y0 - y1) + m0 + m1) t^3
      coefficients_[static_cast<size_t>(i)] = {y0, m0, 3.0 * (y1 - y0) - 2.0 * m0 - m1,
                                               2.0 * (y0 - y1) + m0 + m1};
    }
  }

  double operator()(double x) const {
    if (!(x < end_)) return 0.0;  // beyond the table (and NaN): the function's negligible tail
    const double t = x * perUnit_;
    const int i = static_cast<int>(t);
    const double u = t - i;
    const std::array<double, 4>& c = coefficients_[static_cast<size_t>(i)];
    return c[0] + u * (c[1] + u * (c[2] + u * c[3]));
  }

#ifdef __SSE2__
  /// operator() at the two lanes of x: each lane makes operator()'s IEEE operations in its
  /// order, so each value is operator()'s to the last bit (tested).
  __m128d operator()(__m128d x) const {
    const __m128d inside = _mm_cmplt_pd(x, _mm_set1_pd(end_));  // all ones, or 0 beyond (NaN)
    const __m128d t = _mm_mul_pd(_mm_and_pd(x, inside), _mm_set1_pd(perUnit_));  // beyond: 0
    const __m128i piece = _mm_cvttpd_epi32(t);
    const __m128d u = _mm_sub_pd(t, _mm_cvtepi32_pd(piece));
    const std::array<double, 4>& c0 = coefficients_[static_cast<size_t>(_mm_cvtsi128_si32(piece))];
    const std::array<double, 4>& c1 =
        coefficients_[static_cast<size_t>(_mm_cvtsi128_si32(_mm_shuffle_epi32(piece, 1)))];
    __m128d p = _mm_mul_pd(u, _mm_set_pd(c1[3], c0[3]));
    p = _mm_mul_pd(u, _mm_add_pd(_mm_set_pd(c1[2], c0[2]), p));
    p = _mm_mul_pd(u, _mm_add_pd(_mm_set_pd(c1[1], c0[1]), p));
    p = _mm_add_pd(_mm_set_pd(c1[0], c0[0]), p);
    return _mm_and_pd(p, inside);
  }
#endif

  double end() const {
    return end_;
  }

 private:
  double perUnit_;
  double end_ = 0.0;
  std::vector<std::array<double, 4>> coefficients_;
};

}  // namespace uav::planner

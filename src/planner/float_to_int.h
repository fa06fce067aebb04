#pragma once
/// The planner's float-to-integer conversions, in one place. Converting a double beyond the
/// integer's range, or NaN, is undefined behaviour (-fsanitize=float-cast-overflow reports it),
/// and a far point, a degenerate field or a NaN from a collinear construction can produce one.
/// Each helper compares in double first and converts only a value known to fit, so every
/// conversion is checked the same way; the result for an in-range value is the plain cast's.
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace uav::planner {

/// A count of pieces, cells or steps: ceil(x) clamped to [lo, hi]; NaN gives lo.
inline int ceilCount(double x, int lo, int hi) {
  if (!(x > static_cast<double>(lo))) return lo;  // also NaN
  if (x >= static_cast<double>(hi)) return hi;
  return std::max(lo, static_cast<int>(std::ceil(x)));
}

/// The cell of t (a coordinate in cells from a grid's origin) in a row of n cells, clamped to
/// [0, n): floor(t) for t in range, 0 for NaN.
inline int clampedCell(double t, int n) {
  if (!(t >= 1.0)) return 0;  // below the first cell, and NaN
  if (t >= static_cast<double>(n - 1)) return std::max(n - 1, 0);
  return static_cast<int>(t);
}

/// floor(x) for a hashed cell index: clamped to +-2^62 (far beyond any cell of a field within
/// the +-1e6 km limit); NaN gives nullopt-like `kNoCell`, which callers treat as its own cell.
constexpr int64_t kNoCell = INT64_MIN;
inline int64_t floorCell(double x) {
  constexpr double kLimit = 4.611686018427387904e18;  // 2^62
  if (std::isnan(x)) return kNoCell;
  if (x <= -kLimit) return -static_cast<int64_t>(kLimit);
  if (x >= kLimit) return static_cast<int64_t>(kLimit);
  return static_cast<int64_t>(std::floor(x));
}

/// round(x) (half away from zero, as std::lround) clamped to [lo, hi]; NaN gives lo.
inline int roundedCount(double x, int lo, int hi) {
  if (!(x > static_cast<double>(lo))) return lo;
  if (x >= static_cast<double>(hi)) return hi;
  return std::max(lo, static_cast<int>(std::lround(x)));
}

/// floor(x) as an int, clamped to [lo, hi]; NaN gives lo.
inline int floorClamped(double x, int lo, int hi) {
  if (!(x >= static_cast<double>(lo))) return lo;
  if (x >= static_cast<double>(hi)) return hi;
  return static_cast<int>(std::floor(x));
}

}  // namespace uav::planner

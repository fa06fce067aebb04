#include "geo/printed_degrees.h"

#include <cmath>
#include <cstdio>

namespace uav::geo {

double printedDegrees(double deg) {
  constexpr double scale = 1e8;
  static_assert(kDegreeDecimals == 8, "scale is 10^kDegreeDecimals");
  const double r = std::round(deg * scale) / scale;
  return r == 0.0 ? 0.0 : r;  // no "-0"
}

LatLon printed(const LatLon& p) {
  return {printedDegrees(p.latDeg), printedDegrees(p.lonDeg)};
}

std::string degreesText(double deg) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", kDegreeDecimals, printedDegrees(deg));
  std::string s = text;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

}  // namespace uav::geo

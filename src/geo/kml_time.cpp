#include "geo/kml_time.h"

#include <cmath>
#include <cstdint>
#include <cstdio>

namespace uav::geo {

namespace {

/// The civil date of a day number counted from 1970-01-01 (the proleptic Gregorian calendar).
void civilFromDays(int64_t z, int64_t& year, int& month, int& day) {
  z += 719468;
  const int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const int64_t doe = z - era * 146097;                                       // [0, 146096]
  const int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;  // [0, 399]
  const int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100);                // [0, 365]
  const int64_t mp = (5 * doy + 2) / 153;                                     // [0, 11]
  day = int(doy - (153 * mp + 2) / 5 + 1);
  month = int(mp < 10 ? mp + 3 : mp - 9);
  year = yoe + era * 400 + (month <= 2);
}

}  // namespace

std::string kmlTime(double seconds) {
  constexpr double kYear10000 = 253402300800.0;  // s from 1970-01-01 to 10000-01-01
  if (!(seconds >= 0)) seconds = 0;              // NaN too
  if (!(seconds < kYear10000)) return "9999-12-31T23:59:59Z";
  const int64_t millis = std::llround(seconds * 1000.0);
  if (millis >= int64_t(kYear10000) * 1000) return "9999-12-31T23:59:59Z";
  const int64_t whole = millis / 1000;
  int64_t year = 0;
  int month = 0, day = 0;
  civilFromDays(whole / 86400, year, month, day);
  const int64_t inDay = whole % 86400;
  char text[64];
  int n = std::snprintf(text, sizeof text, "%04lld-%02d-%02dT%02d:%02d:%02d", (long long)year,
                        month, day, int(inDay / 3600), int(inDay / 60 % 60), int(inDay % 60));
  if (millis % 1000 != 0) {
    n += std::snprintf(text + n, sizeof text - n, ".%03d", int(millis % 1000));
    while (text[n - 1] == '0') text[--n] = '\0';
  }
  return std::string(text, n) + "Z";
}

}  // namespace uav::geo

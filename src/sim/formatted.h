#pragma once
/// One number through a printf format, for the text of events, labels and the HUD.
#include <cstdio>
#include <string>

namespace uav::sim {

inline std::string formatted(const char* format, double value) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, value);
  return buf;
}

}  // namespace uav::sim

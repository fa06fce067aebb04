#pragma once
/// Decodes a threat field from fuzzer bytes: any size from 1 km to 2,000,000 km across, up to
/// 24 radars and 4 SAM sites, positions that may snap to a coarse lattice (so duplicates,
/// collinear rows and co-circular grids come up often) or sit on the border, kill radii from 0.
#include <algorithm>
#include <string>

#include "byte_reader.h"
#include "planner/planner.h"
#include "planner/threat_field.h"

namespace uav::fuzz {

inline planner::Vec2 decodePoint(ByteReader& in, double size) {
  switch (in.below(4)) {
    case 0:  // on a lattice of eighths: duplicates, rows, co-circular grids
      return {size * in.below(9) / 8.0, size * in.below(9) / 8.0};
    default:
      return {in.unit() * size, in.unit() * size};
  }
}

inline planner::ThreatField decodeField(ByteReader& in) {
  planner::ThreatField f;
  const double size = in.logIn(0.0, 6.3);  // 1 km .. 2e6 km
  f.battlefield = planner::Rect{{0.0, 0.0}, {size, size}};
  for (int i = 0, n = in.below(25); i < n; ++i) {
    planner::Radar r;
    r.id = "R" + std::to_string(i);
    r.position = decodePoint(in, size);
    r.killRadius = in.flag() ? 0.0 : in.in(0.0, 0.2) * size;
    r.gain = in.logIn(0.0, 12.0);
    f.radars.push_back(r);
  }
  for (int i = 0, n = in.below(5); i < n; ++i) {
    planner::SamSite s;
    s.id = "S" + std::to_string(i);
    s.position = decodePoint(in, size);
    s.relativeHeight = in.in(0.0, 10.0);
    s.gain = in.in(0.0, 1000.0);
    s.range = in.in(0.0, 0.3) * size;
    f.sams.push_back(s);
  }
  return f;
}

}  // namespace uav::fuzz

namespace uav::fuzz {

/// The paper's APF walks in fixed 1 km steps: across a 2,000,000 km field a walk is a million
/// steps, which is a budget (a file may ask for it) rather than logic, and across a 1 km field
/// one step. The fuzz targets scale the step, its arrival distance and its influence distance
/// with the field, so that every field is walked as the paper's 1,000 km one is.
/// The walk is also bounded at 3,000 steps (the paper's field is crossed in about 1,000): the
/// sanitizers and the coverage counters make each step some 50 times dearer.
inline void scaleApfToField(planner::ApfParams& apf, double size) {
  const double scale = size / 1000.0;
  apf.step *= scale;
  apf.goalTolerance *= scale;
  apf.rho0 *= scale;
  apf.maxSteps = 3000;
}

}  // namespace uav::fuzz

#pragma once
/// Simultaneous attack (docs/teams.md): the UAVs a target requires reach it within a window of
/// each other. Each UAV that would be early slows down within its speed range and, where even
/// its lowest speed is too fast, flies whole holding circles at its turn radius first. Pure:
/// path lengths in, speeds and holding circles out.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace uav::team {

/// One UAV's way to the target.
struct Approach {
  double lengthKm = 0.0;    ///< of its planned path to the target
  double minSpeed = 0.25;   ///< km/s
  double maxSpeed = 0.25;   ///< km/s, at least minSpeed
  double turnRadiusKm = 1;  ///< of its holding circles (its turn limit's radius)
};

/// How one UAV keeps the common time.
struct ArrivalTiming {
  double speed = 0.0;      ///< km/s, within its range, flown over its path and holding circles
  int holdingCircles = 0;  ///< whole circles of its turn radius flown on the way
  double arrivalS = 0.0;   ///< from now
};

struct Synchronised {
  bool found = false;    ///< false: no common time within `horizonS` (fixed speeds, no window)
  std::string reason;    ///< why not, when not found
  double commonS = 0.0;  ///< the time the last UAV arrives (the earliest such time)
  double spreadS = 0.0;  ///< last arrival minus first, at most the window
  std::vector<ArrivalTiming> uavs;
};

/// The earliest time T at which every UAV can arrive within [T - windowS, T], no earlier than
/// the slowest UAV's arrival at its top speed, and how each arrives: with the fewest holding
/// circles, then as near T as its speed range allows. Searched up to `horizonS`. Throws
/// std::invalid_argument for a speed range that is not 0 < minSpeed <= maxSpeed, a radius or a
/// length that is negative or not finite, or a negative window.
Synchronised synchroniseArrivals(const std::vector<Approach>& approaches, double windowS,
                                 double horizonS = 1.0e6);

/// How one UAV arrives within [commonS - windowS, commonS] from now: the fewest holding
/// circles, then as late as its speed range allows; nullopt when it cannot. A common time
/// once found is kept this way while every UAV can still make it (team::TeamWorld): found
/// afresh each step, the earliest time of UAVs of fixed speeds can jump between far apart
/// solutions with the rounding of their ways.
std::optional<ArrivalTiming> timingFor(const Approach& approach, double commonS, double windowS);

}  // namespace uav::team

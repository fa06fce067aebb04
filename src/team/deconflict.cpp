#include "team/deconflict.h"

#include <cmath>
#include <stdexcept>

namespace uav::team {

TimedTrack predictedTrack(const PlannedFlight& flight, double delayS) {
  TimedTrack track;
  if (flight.path.empty()) return track;
  if (!(flight.speedKmPerS > 0.0))
    throw std::invalid_argument("predictedTrack: the speed must be positive");
  double t = flight.startS;
  track.push_back({t, flight.path.front()});
  t += delayS;
  if (delayS > 0.0) track.push_back({t, flight.path.front()});
  for (size_t i = 1; i < flight.path.size(); ++i) {
    t += (flight.path[i] - flight.path[i - 1]).norm() / flight.speedKmPerS;
    track.push_back({t, flight.path[i]});
  }
  return track;
}

TimingResolution deconflictByTiming(const std::vector<PlannedFlight>& flights,
                                    double minSeparationKm, double stepS, double maxDelayS) {
  if (!(stepS > 0.0) || !(maxDelayS >= 0.0))
    throw std::invalid_argument("deconflictByTiming: the step must be positive, the wait >= 0");
  TimingResolution out;
  std::vector<TimedTrack> fixed;
  for (size_t u = 0; u < flights.size(); ++u) {
    double chosen = -1.0;
    for (double d = 0.0; d <= maxDelayS + 1e-9 && chosen < 0.0; d += stepS) {
      // Only its own pairs: the earlier UAVs' conflicts with each other are as they are.
      const TimedTrack mine = predictedTrack(flights[u], d);
      bool clear = true;
      for (size_t e = 0; e < fixed.size() && clear; ++e)
        clear = checkSeparation({fixed[e], mine}, minSeparationKm).conflicts.empty();
      if (clear) chosen = d;
    }
    if (chosen < 0.0) {
      out.unresolved.push_back(u);
      chosen = 0.0;
    }
    out.delaysS.push_back(chosen);
    fixed.push_back(predictedTrack(flights[u], chosen));
  }
  out.predicted = checkSeparation(fixed, minSeparationKm);
  return out;
}

}  // namespace uav::team

// Writes a scale scenario (scale_scenario.h) for timing a whole `uavsim run` and its peak
// memory at 10 to 100,000 threats (scripts/bench-scale.sh).
//   scale_scenario RADARS uniform|clustered > FILE.json
#include "scale_scenario.h"

#include <iostream>
#include <string>

int main(int argc, char** argv) {
  if (argc != 3 || (std::string(argv[2]) != "uniform" && std::string(argv[2]) != "clustered")) {
    std::cerr << "usage: scale_scenario RADARS uniform|clustered > FILE.json\n";
    return 2;
  }
  std::cout << uav::bench::scaleScenarioJson(std::stoi(argv[1]),
                                             std::string(argv[2]) == "clustered")
                   .dump()
            << "\n";
  return 0;
}

#pragma once
/// The progress line of `uavsim campaign` on stderr, redrawn in place: runs finished, failed
/// missions, errors, the rate of this invocation and the time left at that rate.
#include <chrono>
#include <cstddef>
#include <string>

namespace uav::campaign {

struct CampaignTotals;

class ProgressLine {
 public:
  ProgressLine(std::string name, size_t runs, bool enabled);
  /// Redraws at most five times a second; `final` always draws and ends the line.
  void show(const CampaignTotals& totals, bool final);
  /// The text of the line (without the carriage return), for tests.
  std::string text(const CampaignTotals& totals, double elapsedSeconds) const;

 private:
  std::string name_;
  size_t runs_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_, lastDrawn_;
  bool drawn_ = false;
};

/// "45 s", "3 min 20 s", "2 h 05 min".
std::string formatDuration(double seconds);

}  // namespace uav::campaign

#include "campaign/progress_line.h"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "campaign/campaign_runner.h"

namespace uav::campaign {

std::string formatDuration(double seconds) {
  char text[64];
  const long s = std::lround(std::max(0.0, seconds));
  if (s < 60)
    std::snprintf(text, sizeof text, "%ld s", s);
  else if (s < 3600)
    std::snprintf(text, sizeof text, "%ld min %02ld s", s / 60, s % 60);
  else
    std::snprintf(text, sizeof text, "%ld h %02ld min", s / 3600, (s / 60) % 60);
  return text;
}

ProgressLine::ProgressLine(std::string name, size_t runs, bool enabled)
    : name_(std::move(name)),
      runs_(runs),
      enabled_(enabled),
      start_(std::chrono::steady_clock::now()) {}

std::string ProgressLine::text(const CampaignTotals& t, double elapsed) const {
  const size_t finished = t.skipped + t.done;
  std::string line =
      "campaign " + name_ + ": " + std::to_string(finished) + "/" + std::to_string(runs_) + " runs";
  if (t.skipped) line += " (" + std::to_string(t.skipped) + " done before)";
  line += ", " + std::to_string(t.failed) + " failed";
  if (t.errors) line += ", " + std::to_string(t.errors) + " errors";
  if (t.done > 0 && elapsed > 0) {
    const double rate = double(t.done) / elapsed;
    char r[64];
    std::snprintf(r, sizeof r, ", %.1f runs/s", rate);
    line += r;
    const size_t left = runs_ > finished + t.errors ? runs_ - finished - t.errors : 0;
    if (left > 0) line += ", " + formatDuration(double(left) / rate) + " left";
  }
  return line;
}

void ProgressLine::show(const CampaignTotals& totals, bool final) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!final && drawn_ && now - lastDrawn_ < std::chrono::milliseconds(200)) return;
  lastDrawn_ = now;
  drawn_ = true;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  // \033[K clears what a longer previous line left on the right.
  std::cerr << "\r" << text(totals, elapsed) << "\033[K" << (final ? "\n" : "") << std::flush;
}

}  // namespace uav::campaign

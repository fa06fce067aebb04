#pragma once
// SIGINT and SIGTERM during a long command (`run` with frames or a video): the first one asks
// the command to stop after the current step and write what it has, whole; a second one ends the
// process at once (the outputs already written are whole: temporary name, then rename).
#include <csignal>

namespace uav::cli {

/// Catches SIGINT and SIGTERM while it lives, and restores the previous handlers after.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  /// The signal received (SIGINT or SIGTERM), or 0.
  int received() const;
  /// "SIGINT" or "SIGTERM".
  static const char* name(int signal);

 private:
  struct sigaction previousInt_ {
  }, previousTerm_{};
};

}  // namespace uav::cli

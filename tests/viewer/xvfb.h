#pragma once
// A private X server for tests: Xvfb on a free display number, started and stopped by the test.
#include <sys/types.h>

#include <string>

namespace uav::testing {

/// Starts `Xvfb -displayfd` (it picks a free display number and reports it when it is ready)
/// with one 1280x1024 screen of depth 24, and stops it in the destructor. Throws
/// std::runtime_error naming the Debian package when Xvfb is missing or does not start within
/// 20 s. The server dies with the test process if that is killed.
class Xvfb {
 public:
  Xvfb();
  ~Xvfb();
  Xvfb(const Xvfb&) = delete;
  Xvfb& operator=(const Xvfb&) = delete;

  /// ":N"
  const std::string& display() const { return display_; }

 private:
  pid_t pid_ = -1;
  std::string display_;
};

}  // namespace uav::testing

#pragma once
// Ctrl-C during long calls. Python runs its signal handlers (SIGINT -> KeyboardInterrupt) only
// on the main thread and only between bytecodes, so a call that runs in C++ with the GIL
// released must ask for them itself: SignalPoll takes the GIL briefly, at most every
// kSignalPollInterval, to run PyErr_CheckSignals. Calls that step a world poll between steps;
// calls with no such points (a plan, a frame) run on a thread of their own while the caller
// polls (runInterruptibly).
#include <pybind11/pybind11.h>

#include <chrono>
#include <functional>
#include <memory>
#include <optional>

namespace uav::python {

namespace py = pybind11;

/// How often a long call lets Python run its signal handlers: well within the second a user
/// waits after Ctrl-C, and rare enough to cost nothing (taking the GIL is microseconds).
inline constexpr std::chrono::milliseconds kSignalPollInterval{50};

/// Made with the GIL held at the start of a call; interrupted() is then asked with the GIL
/// released. On a thread other than the main one it never takes the GIL and says false.
class SignalPoll {
 public:
  SignalPoll();
  /// True once a signal handler has raised (its exception is then set on this thread, to be
  /// thrown by throwIfRaised()). Takes the GIL only when kSignalPollInterval has passed.
  bool interrupted();
  /// With the GIL held again: throws the handler's exception (KeyboardInterrupt), if any.
  void throwIfRaised() const;

 private:
  bool mainThread_ = false;
  bool raised_ = false;
  std::chrono::steady_clock::time_point last_;
};

/// Runs `job` on a thread of its own while the calling thread waits for it with the GIL
/// released, polling for signals (SignalPoll). Rethrows the job's exception. When a signal
/// handler raises (Ctrl-C), throws that at once; the job runs on to its end in the background,
/// its result dropped, and the interpreter waits for it at exit (waitForBackgroundJobs). So the
/// job must own everything it touches (captured by value or shared_ptr), and must not touch
/// Python objects.
void runInterruptibly(std::function<void()> job);

/// The same, for a job with a result.
template <class Result>
Result runInterruptibly(std::function<Result()> job) {
  auto result = std::make_shared<std::optional<Result>>();
  runInterruptibly(
      std::function<void()>([result, job = std::move(job)] { result->emplace(job()); }));
  return std::move(**result);
}

/// Blocks (with the GIL released) until every job left running in the background by an
/// interrupted call has ended. Registered with atexit, so none outlives the interpreter.
void waitForBackgroundJobs();

}  // namespace uav::python

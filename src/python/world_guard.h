#pragma once
// One call at a time on a World: the calls release the GIL while they run, so without this two
// Python threads could step one world at once and corrupt it.
#include <atomic>
#include <thread>

namespace uav::python {

/// Whether a World is in a call, and which. Lives in the World.
class WorldUse {
 public:
  std::atomic<bool> busy{false};
  std::atomic<std::thread::id> owner{};
  std::atomic<const char*> call{""};
};

/// Claims a World for one call (of the name given, e.g. "run") for its lifetime, or throws
/// RuntimeError "World is busy in another thread (World.run() is running there) ...", naming
/// both calls, when another call holds it. Never waits, so it can never deadlock with the GIL.
class WorldCall {
 public:
  WorldCall(WorldUse& use, const char* call);
  ~WorldCall();
  WorldCall(const WorldCall&) = delete;
  WorldCall& operator=(const WorldCall&) = delete;

 private:
  WorldUse& use_;
};

}  // namespace uav::python

#include "python/world_guard.h"

#include <stdexcept>
#include <string>

namespace uav::python {

WorldCall::WorldCall(WorldUse& use, const char* call) : use_(use) {
  if (use_.busy.exchange(true, std::memory_order_acquire)) {
    std::string running = use_.call.load();
    running = running.empty() ? "another call" : "World." + running;  // empty: just claimed
    const std::string asked = call;
    if (use_.owner.load() == std::this_thread::get_id())  // a signal handler, mid-call
      throw std::runtime_error("World is busy: World." + asked + " was called while " + running +
                               " is still running on this same thread (from a signal handler?); "
                               "call it after that returns");
    throw std::runtime_error("World is busy in another thread (" + running +
                             " is running there), so World." + asked +
                             " cannot run now: a World takes one call at a time; give each "
                             "thread its own World, or wait for the other thread first");
  }
  use_.owner.store(std::this_thread::get_id());
  use_.call.store(call);
}

WorldCall::~WorldCall() {
  use_.owner.store(std::thread::id{});
  use_.call.store("");
  use_.busy.store(false, std::memory_order_release);
}

}  // namespace uav::python

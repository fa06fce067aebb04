#include "python/interruptible.h"

#include <condition_variable>
#include <mutex>
#include <thread>

namespace uav::python {
namespace {

/// Jobs still running after the call that started them was interrupted (or still running).
struct BackgroundJobs {
  std::mutex lock;
  std::condition_variable ended;
  size_t running = 0;
};

BackgroundJobs& backgroundJobs() {
  // Never destroyed: a job may end after static destructors have begun.
  static auto* jobs = new BackgroundJobs;
  return *jobs;
}

/// One job's completion, shared by the job's thread and the call waiting for it.
struct JobState {
  std::mutex lock;
  std::condition_variable ended;
  bool done = false;
  std::exception_ptr error;
};

}  // namespace

SignalPoll::SignalPoll() : last_(std::chrono::steady_clock::now()) {
  const py::object mainThread = py::module_::import("threading").attr("main_thread")();
  mainThread_ = mainThread.attr("ident").cast<unsigned long>() == PyThread_get_thread_ident();
}

bool SignalPoll::interrupted() {
  if (raised_) return true;
  if (!mainThread_) return false;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < kSignalPollInterval) return false;
  last_ = now;
  const py::gil_scoped_acquire gil;
  // The handler's exception stays set on this thread's state until throwIfRaised() fetches it.
  raised_ = PyErr_CheckSignals() != 0;
  return raised_;
}

void SignalPoll::throwIfRaised() const {
  if (raised_) throw py::error_already_set();
}

void runInterruptibly(std::function<void()> job) {
  SignalPoll poll;
  auto state = std::make_shared<JobState>();
  BackgroundJobs& jobs = backgroundJobs();
  {
    const std::lock_guard<std::mutex> lock(jobs.lock);
    ++jobs.running;
  }
  auto body = [state, job = std::move(job), &jobs]() mutable {
    try {
      job();
    } catch (...) {
      state->error = std::current_exception();
    }
    job = nullptr;  // what it owns goes now, before anyone is told it has ended
    {
      const std::lock_guard<std::mutex> lock(state->lock);
      state->done = true;
    }
    state->ended.notify_all();
    const std::lock_guard<std::mutex> lock(jobs.lock);
    --jobs.running;
    jobs.ended.notify_all();
  };
  try {
    std::thread(std::move(body)).detach();
  } catch (...) {  // no thread to be had: nothing runs, nothing to wait for at exit
    const std::lock_guard<std::mutex> lock(jobs.lock);
    --jobs.running;
    throw;
  }
  {
    const py::gil_scoped_release release;
    std::unique_lock<std::mutex> lock(state->lock);
    while (!state->ended.wait_for(lock, kSignalPollInterval, [&] { return state->done; })) {
      lock.unlock();
      if (poll.interrupted()) break;
      lock.lock();
    }
  }
  poll.throwIfRaised();
  if (state->error) std::rethrow_exception(state->error);
}

void waitForBackgroundJobs() {
  const py::gil_scoped_release release;
  BackgroundJobs& jobs = backgroundJobs();
  std::unique_lock<std::mutex> lock(jobs.lock);
  jobs.ended.wait(lock, [&] { return jobs.running == 0; });
}

}  // namespace uav::python

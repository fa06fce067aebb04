#pragma once
/// PNGs encoded and written on worker threads (writePng, png_writer.h), so that rendering a
/// video's frames does not wait for the encoder.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/image.h"

namespace uav::render {

/// Outcome of a batch of asynchronous PNG writes.
struct PngWriteStatus {
  bool ok = true;           ///< every write since the last finish() succeeded
  std::size_t written = 0;  ///< files written since the last finish()
  std::size_t failed = 0;   ///< writes that failed since the last finish()
  std::string firstError;   ///< message of the first failure, empty when ok
};

/// Encodes and writes PNGs on worker threads, so rendering does not wait for the encoder.
/// The queue is bounded: submit() blocks while it is full, so memory stays bounded at
/// (queueCapacity + threads) images.
class AsyncPngWriter {
 public:
  /// `threads` workers (at least 1), at most `queueCapacity` images waiting (at least 1).
  explicit AsyncPngWriter(int threads = 2, std::size_t queueCapacity = 4);
  /// Waits for the queued writes (as finish()) and stops the workers.
  ~AsyncPngWriter();
  AsyncPngWriter(const AsyncPngWriter&) = delete;
  AsyncPngWriter& operator=(const AsyncPngWriter&) = delete;

  /// Queues `image` to be written to `path` (see writePng). Blocks while the queue is full.
  void submit(std::string path, Image image);
  /// Waits until every submitted image is written and returns the outcome since the previous
  /// finish() (then resets it). The writer can be used again afterwards.
  PngWriteStatus finish();

 private:
  struct Job {
    std::string path;
    Image image;
  };
  void work();

  std::mutex mutex_;
  std::condition_variable notEmpty_;  // workers wait here for jobs
  std::condition_variable notFull_;   // submit() waits here for room
  std::condition_variable idle_;      // finish() waits here for the queue to drain
  std::deque<Job> queue_;
  std::size_t capacity_;
  std::size_t busy_ = 0;  // jobs taken by workers and not yet done
  bool stopping_ = false;
  PngWriteStatus status_;
  std::vector<std::thread> workers_;
};

}  // namespace uav::render

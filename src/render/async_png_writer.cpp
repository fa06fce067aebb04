#include "render/async_png_writer.h"

#include <algorithm>

#include "render/png_writer.h"

namespace uav::render {

AsyncPngWriter::AsyncPngWriter(int threads, std::size_t queueCapacity)
    : capacity_(std::max<std::size_t>(queueCapacity, 1)) {
  const int count = std::max(threads, 1);
  workers_.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) workers_.emplace_back([this] { work(); });
}

AsyncPngWriter::~AsyncPngWriter() {
  {
    std::unique_lock lock(mutex_);
    idle_.wait(lock, [this] { return queue_.empty() && busy_ == 0; });
    stopping_ = true;
  }
  notEmpty_.notify_all();
  for (std::thread& worker : workers_) worker.join();
}

void AsyncPngWriter::submit(std::string path, Image image) {
  {
    std::unique_lock lock(mutex_);
    notFull_.wait(lock, [this] { return queue_.size() < capacity_; });
    queue_.push_back(Job{std::move(path), std::move(image)});
  }
  notEmpty_.notify_one();
}

PngWriteStatus AsyncPngWriter::finish() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [this] { return queue_.empty() && busy_ == 0; });
  PngWriteStatus status = status_;
  status_ = PngWriteStatus{};
  return status;
}

void AsyncPngWriter::work() {
  while (true) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      notEmpty_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopping and nothing left
      job = std::move(queue_.front());
      queue_.pop_front();
      ++busy_;
    }
    notFull_.notify_one();
    std::string error;
    try {
      writePng(job.path, job.image);
    } catch (const std::exception& e) {
      error = e.what();
    }
    const bool ok = error.empty();
    {
      std::lock_guard lock(mutex_);
      --busy_;
      if (ok) {
        ++status_.written;
      } else {
        ++status_.failed;
        if (status_.ok) status_.firstError = error;
        status_.ok = false;
      }
    }
    idle_.notify_all();
  }
}

}  // namespace uav::render

#pragma once
/// A plain fork-join loop over indices: the refined method's candidates and the edge costs of
/// large roadmaps. Each index is done exactly once and results go to per-index slots, so the
/// answer does not depend on the number of threads.
#include <algorithm>
#include <thread>
#include <vector>

namespace uav::planner {

/// Calls f(0) .. f(n - 1) on up to `threads` threads (0: the machine's cores), each index once.
/// Fewer than `minPerThread` indices per thread run on fewer threads (a thread costs ~0.1 ms).
template <typename F>
void parallelFor(size_t n, size_t threads, F&& f, size_t minPerThread = 1) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
#ifdef UAVSIM_SINGLE_THREADED
  threads = 1;  // the fuzzing build: what an input covers is the same on every machine
#endif
  threads = std::min(threads, n / std::max<size_t>(minPerThread, 1));
  if (threads <= 1) {
    for (size_t i = 0; i < n; ++i) f(i);
    return;
  }
  // Many cheap indices (edge costs): contiguous blocks, so that threads do not write to the
  // same cache lines. Few costly ones (candidates): interleaved, which balances them better.
  const bool blocks = n >= 1024;
  std::vector<std::thread> pool;
  for (size_t t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      if (blocks) {
        for (size_t i = n * t / threads; i < n * (t + 1) / threads; ++i) f(i);
      } else {
        for (size_t i = t; i < n; i += threads) f(i);
      }
    });
  for (std::thread& th : pool) th.join();
}

}  // namespace uav::planner

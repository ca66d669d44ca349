// Runs independent tasks 0..count-1 on a few threads. Results must not depend
// on the thread count: tasks write only their own slots, and any ordering is
// done by the caller afterwards.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace gaitlab {

// The threads a `threads` setting means: 0 is every core.
inline unsigned thread_count(unsigned threads) {
  return threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : threads;
}

// Calls task(i) for every i in [0, count) on up to `threads` threads (0: all
// cores), the calling thread among them. The first exception a task throws
// stops the remaining tasks and is rethrown here.
template <typename Task>
void parallel_for(std::size_t count, unsigned threads, Task&& task) {
  threads = static_cast<unsigned>(
      std::min<std::size_t>(thread_count(threads), std::max<std::size_t>(count, 1)));
  std::atomic<std::size_t> next{0};
  std::vector<std::exception_ptr> errors(threads);
  const auto work = [&](unsigned worker) {
    try {
      for (std::size_t i; (i = next.fetch_add(1)) < count;) task(i);
    } catch (...) {
      errors[worker] = std::current_exception();
      next = count;  // stop the others early
    }
  };
  {
    std::vector<std::jthread> pool;
    for (unsigned w = 1; w < threads; ++w) pool.emplace_back(work, w);
    work(0);
  }
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace gaitlab

// Work done on a few threads and taken in order: results that must reach a
// file (or any sink) in index order, whatever the thread count (a study's
// trial records, a CSV's blocks of formatted rows).
#pragma once

#include <condition_variable>
#include <cstddef>
#include <map>
#include <mutex>
#include <type_traits>
#include <utility>

#include "parallel/parallel_for.hpp"

namespace gaitlab {

// Calls produce(i) for every i in [0, count) on up to `threads` threads (0:
// all cores), and consume(result) with the results in index order, one call
// at a time (under a lock, by the thread that finished the next index). A
// result finished ahead of its turn waits in a buffer, and no produce starts
// more than `window` indices ahead of the next result consumed, so at most
// window + threads results are held at once. The first exception, of a
// produce or a consume, stops the rest and is rethrown; once a consume has
// thrown, no result reaches consume again.
template <typename Produce, typename Consume>
void ordered_parallel_for(std::size_t count, unsigned threads, std::size_t window,
                          Produce&& produce, Consume&& consume) {
  using Result = std::invoke_result_t<Produce&, std::size_t>;
  std::mutex mutex;
  std::condition_variable advanced;
  std::map<std::size_t, Result> ahead;  // finished before their turn
  std::size_t next = 0;                 // the next index consume takes
  bool failed = false;
  const auto run_one = [&](std::size_t i) {
    {
      std::unique_lock lock(mutex);
      advanced.wait(lock, [&] { return failed || i < next + window; });
      if (failed) return;
    }
    Result result = produce(i);
    {
      const std::lock_guard lock(mutex);
      if (failed) return;
      if (i != next) {
        ahead.emplace(i, std::move(result));
        return;  // its turn comes with the thread that finishes `next`
      }
      try {
        consume(std::move(result));
        for (++next; !ahead.empty() && ahead.begin()->first == next; ++next) {
          consume(std::move(ahead.begin()->second));
          ahead.erase(ahead.begin());
        }
      } catch (...) {
        failed = true;  // under the lock: no later result reaches consume
        throw;
      }
    }
    advanced.notify_all();
  };
  parallel_for(count, threads, [&](std::size_t i) {
    try {
      run_one(i);
    } catch (...) {
      // The next result may never come: wake the threads waiting for it.
      {
        const std::lock_guard lock(mutex);
        failed = true;
      }
      advanced.notify_all();
      throw;
    }
  });
}

}  // namespace gaitlab

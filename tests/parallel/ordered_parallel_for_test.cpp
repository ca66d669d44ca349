#include "parallel/ordered_parallel_for.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace gaitlab {
namespace {

// A produce whose time varies with the index, so that later indices often
// finish first and wait their turn.
void uneven_work(std::size_t i) {
  std::this_thread::sleep_for(std::chrono::microseconds((i * 7919) % 13 * 50));
}

TEST(OrderedParallelFor, ConsumesEveryResultInIndexOrder) {
  for (unsigned threads : {1u, 2u, 3u, 8u}) {
    std::vector<std::size_t> seen;
    ordered_parallel_for(
        200, threads, 4,
        [](std::size_t i) {
          uneven_work(i);
          return i * i;
        },
        [&](std::size_t value) { seen.push_back(value); });
    ASSERT_EQ(seen.size(), 200u) << threads;
    for (std::size_t i = 0; i < seen.size(); ++i) ASSERT_EQ(seen[i], i * i) << threads;
  }
}

TEST(OrderedParallelFor, StartsNoWorkMoreThanTheWindowAheadOfTheConsumer) {
  // Every produce records how far it starts ahead of the results consumed
  // so far: never `window` or more.
  const std::size_t window = 3;
  std::atomic<std::size_t> consumed{0}, furthest{0};
  ordered_parallel_for(
      100, 4, window,
      [&](std::size_t i) {
        const std::size_t ahead = i - consumed.load();
        for (std::size_t f = furthest.load();
             ahead > f && !furthest.compare_exchange_weak(f, ahead);) {
        }
        uneven_work(i);
        return i;
      },
      [&](std::size_t) { ++consumed; });
  EXPECT_EQ(consumed.load(), 100u);
  EXPECT_LT(furthest.load(), window);
}

// Runs 1,000 indices on `threads`, produce throwing at index produce_fails
// and consume at consume_fails (none for -1); expects the run to throw and
// returns what reached consume.
std::vector<std::size_t> consumed_before_a_failure(unsigned threads, long produce_fails,
                                                   long consume_fails) {
  std::vector<std::size_t> seen;
  EXPECT_THROW(ordered_parallel_for(
                   1000, threads, 8,
                   [&](std::size_t i) {
                     if (static_cast<long>(i) == produce_fails) throw std::runtime_error("failed");
                     uneven_work(i);
                     return i;
                   },
                   [&](std::size_t i) {
                     if (static_cast<long>(i) == consume_fails) throw std::runtime_error("full");
                     seen.push_back(i);
                   }),
               std::runtime_error)
      << threads;
  return seen;
}

TEST(OrderedParallelFor, AFailedProduceStopsTheRestAndIsRethrown) {
  for (unsigned threads : {1u, 2u, 4u}) {
    const std::vector<std::size_t> seen = consumed_before_a_failure(threads, 37, -1);
    // What was consumed is a prefix, and it stops at the failed index.
    ASSERT_LE(seen.size(), 37u) << threads;
    for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], i);
  }
}

TEST(OrderedParallelFor, NoResultReachesConsumeAfterItThrew) {
  for (unsigned threads : {1u, 2u, 4u}) {
    ASSERT_EQ(consumed_before_a_failure(threads, -1, 20).size(), 20u) << threads;
  }
}

}  // namespace
}  // namespace gaitlab

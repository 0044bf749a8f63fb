#include "voroswarm/parallel/thread_pool.hpp"

#include <gtest/gtest.h>

#include <numeric>
#include <set>
#include <stdexcept>
#include <vector>

namespace voroswarm::parallel {
namespace {

// Every index is visited exactly once, by chunks no longer than the grain, for counts around the
// grain and pools of one to four threads.
TEST(ThreadPool, EveryIndexOnceInChunksOfTheGrain) {
  for (std::size_t threads = 1; threads <= 4; ++threads) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.size(), threads);
    for (const std::size_t count : {0u, 1u, 6u, 7u, 8u, 1000u}) {
      std::vector<int> visits(count, 0);
      std::vector<std::size_t> workers(count, 99);
      pool.for_each_chunk(count, 7, [&](std::size_t begin, std::size_t end, std::size_t worker) {
        EXPECT_LE(end - begin, 7u);
        EXPECT_EQ(begin % 7, 0u);
        for (std::size_t i = begin; i < end; ++i) ++visits[i], workers[i] = worker;
      });
      for (std::size_t i = 0; i < count; ++i) {
        EXPECT_EQ(visits[i], 1) << "index " << i << " of " << count << " on " << threads << " threads";
        EXPECT_LT(workers[i], threads);
      }
    }
  }
}

// Many small jobs in a row (the simulator hands out several per step): none lost, none mixed.
TEST(ThreadPool, ThousandsOfJobsInARow) {
  ThreadPool pool(3);
  std::vector<long> slot(64, 0);
  for (int job = 0; job < 5000; ++job)
    pool.for_each_chunk(slot.size(), 4, [&](std::size_t begin, std::size_t end, std::size_t) {
      for (std::size_t i = begin; i < end; ++i) slot[i] += job;
    });
  const long expected = 5000L * 4999L / 2;
  for (const long v : slot) EXPECT_EQ(v, expected);
}

// Per-index results summed afterwards in index order: the same bits on any pool.
TEST(ThreadPool, ResultsSummedInIndexOrderAreTheSameBitsForAnyThreadCount) {
  auto sum_with = [](std::size_t threads) {
    ThreadPool pool(threads);
    std::vector<double> term(10'000);
    pool.for_each_chunk(term.size(), 64, [&](std::size_t begin, std::size_t end, std::size_t) {
      for (std::size_t i = begin; i < end; ++i) term[i] = 1.0 / (1.0 + static_cast<double>(i) * 0.37);
    });
    return std::accumulate(term.begin(), term.end(), 0.0);
  };
  const double one = sum_with(1);
  EXPECT_EQ(sum_with(2), one);
  EXPECT_EQ(sum_with(3), one);
}

TEST(ThreadPool, TheFirstExceptionReachesTheCallerAndThePoolGoesOn) {
  ThreadPool pool(2);
  EXPECT_THROW(pool.for_each_chunk(100, 1,
                                   [](std::size_t begin, std::size_t, std::size_t) {
                                     if (begin == 42) throw std::runtime_error("chunk 42");
                                   }),
               std::runtime_error);
  std::vector<int> visits(100, 0);
  pool.for_each_chunk(100, 1, [&](std::size_t begin, std::size_t, std::size_t) { ++visits[begin]; });
  for (const int v : visits) EXPECT_EQ(v, 1);
}

TEST(ThreadPool, WithoutAPoolTheWholeRangeIsOneChunkOnWorkerZero) {
  std::set<std::pair<std::size_t, std::size_t>> chunks;
  for_each_chunk(nullptr, 10, 3, [&](std::size_t begin, std::size_t end, std::size_t worker) {
    EXPECT_EQ(worker, 0u);
    chunks.insert({begin, end});
  });
  EXPECT_EQ(chunks, (std::set<std::pair<std::size_t, std::size_t>>{{0, 10}}));
  EXPECT_GE(thread_count(0), 1u);
  EXPECT_EQ(thread_count(5), 5u);
}

}  // namespace
}  // namespace voroswarm::parallel

// ParallelMap / ParallelFor: index order, thread-count independence, exceptions.

#include "optimize/parallel/parallel_map.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>

namespace dctsync::optimize {
namespace {

TEST(ParallelMapTest, ReturnsResultsInIndexOrderForAnyThreadCount) {
  auto fn = [](std::size_t i) { return std::sin(static_cast<double>(i)) * 1e3; };
  const auto reference = ParallelMap(257, fn, 1);
  ASSERT_EQ(reference.size(), 257u);
  for (std::size_t i = 0; i < reference.size(); ++i) EXPECT_EQ(reference[i], fn(i));
  for (int threads : {2, 3, 8, 1000}) EXPECT_EQ(ParallelMap(257, fn, threads), reference) << threads;
}

TEST(ParallelMapTest, EmptyAndDefaultThreadCount) {
  EXPECT_TRUE(ParallelMap(0, [](std::size_t i) { return i; }).empty());
  EXPECT_GE(ResolveThreadCount(0), 1);
  EXPECT_EQ(ResolveThreadCount(3), 3);
  const auto v = ParallelMap(5, [](std::size_t i) { return std::to_string(i); });
  EXPECT_EQ(v, (std::vector<std::string>{"0", "1", "2", "3", "4"}));
}

TEST(ParallelMapTest, RunsEveryTaskExactlyOnce) {
  std::vector<std::atomic<int>> hits(1000);
  ParallelFor(hits.size(), [&](std::size_t i) { hits[i]++; }, 4);
  for (auto& h : hits) EXPECT_EQ(h.load(), 1);
}

TEST(ParallelMapTest, RethrowsTheLowestFailingIndexOnTheCallingThread) {
  for (int threads : {1, 2, 4}) {
    std::atomic<int> ran{0};
    try {
      ParallelMap(
          100,
          [&](std::size_t i) -> int {
            ++ran;
            if (i == 17 || i == 63) throw std::runtime_error("task " + std::to_string(i));
            return static_cast<int>(i);
          },
          threads);
      FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "task 17") << threads;
    }
    EXPECT_EQ(ran.load(), 100) << "all tasks still run";
  }
}

}  // namespace
}  // namespace dctsync::optimize

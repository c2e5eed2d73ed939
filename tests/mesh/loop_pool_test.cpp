// LoopPool: every iteration once, for run and for start/finish with work in between.
#include "mesh/loop_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <vector>

namespace quadra::mesh {
namespace {

/// A body that counts the visits of each index and records which slots ran it.
struct Counting {
  std::vector<std::atomic<int>> visits;
  std::vector<std::atomic<int>> by_slot;
  explicit Counting(std::size_t n, std::size_t slots) : visits(n), by_slot(slots) {}
  LoopPool::Body body() {
    return [this](std::size_t begin, std::size_t end, std::size_t slot) {
      for (std::size_t i = begin; i < end; ++i) visits[i].fetch_add(1);
      by_slot[slot].fetch_add(int(end - begin));
    };
  }
  [[nodiscard]] bool each_once() const {
    for (const auto& v : visits)
      if (v.load() != 1) return false;
    return true;
  }
};

TEST(LoopPool, RunVisitsEveryIndexOnce) {
  LoopPool pool(3);
  ASSERT_EQ(pool.size(), 3u);
  for (std::size_t n : {0u, 1u, 7u, 64u, 1000u}) {
    Counting c(n, pool.size());
    pool.run(n, 5, c.body());
    EXPECT_TRUE(c.each_once()) << n;
  }
}

TEST(LoopPool, StartReturnsAndFinishCompletesTheJob) {
  LoopPool pool(2);
  for (int round = 0; round < 50; ++round) {
    Counting c(300, pool.size());
    const LoopPool::Body body = c.body();
    pool.start(300, 4, body);
    // The caller's own work while the worker takes chunks (the fill inserts a batch here).
    long sum = 0;
    for (int i = 0; i < 10000; ++i) sum += i;
    EXPECT_EQ(sum, 49995000);
    pool.finish();
    EXPECT_TRUE(c.each_once()) << round;
    EXPECT_EQ(c.by_slot[0].load() + c.by_slot[1].load(), 300);
  }
  pool.finish();  // nothing pending: no effect
  Counting c(10, pool.size());
  pool.run(10, 1, c.body());  // the pool still runs jobs after start/finish
  EXPECT_TRUE(c.each_once());
}

TEST(LoopPool, EmptyStartIsFinishedAtOnce) {
  LoopPool pool(2);
  Counting c(0, pool.size());
  const LoopPool::Body body = c.body();
  pool.start(0, 4, body);
  pool.finish();
  EXPECT_EQ(c.by_slot[0].load() + c.by_slot[1].load(), 0);
}

}  // namespace
}  // namespace quadra::mesh

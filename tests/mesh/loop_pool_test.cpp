// LoopPool: every iteration once, for run and for start/finish with work in between.
#include "mesh/loop_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstddef>
#include <thread>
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

TEST(LoopPool, StartReturnsAndFinishWaitsForTheWorkersChunk) {
  // One chunk, taken by the worker: start() returns while the worker runs it (the caller sees
  // it begin), and finish() returns only after the worker's chunk is done (run() is the two in
  // a row: a caller reads the workers' results right after it).
  LoopPool pool(2);
  for (int round = 0; round < 20; ++round) {
    std::atomic<bool> begun{false}, release{false}, done{false};
    const LoopPool::Body body = [&](std::size_t, std::size_t, std::size_t slot) {
      ASSERT_NE(slot, 0u);  // the caller must not have taken it: it only waits below
      begun = true;
      while (!release) std::this_thread::yield();
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      done = true;
    };
    pool.start(1, 1, body);
    while (!begun) std::this_thread::yield();  // start() returned and the worker is running
    EXPECT_FALSE(done);
    release = true;
    pool.finish();
    EXPECT_TRUE(done) << round;
  }
  Counting c(300, pool.size());
  const LoopPool::Body body = c.body();
  pool.start(300, 4, body);
  pool.finish();
  EXPECT_TRUE(c.each_once());
  pool.finish();  // nothing pending: no effect
  Counting again(10, pool.size());
  pool.run(10, 1, again.body());  // the pool still runs jobs after start/finish
  EXPECT_TRUE(again.each_once());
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

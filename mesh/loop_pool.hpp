#pragma once
// A small pool of worker threads for loops whose iterations are independent (smoothing's
// colours, the fill's face plans).
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace quadra::mesh {

/// The thread count for a `threads` option: itself if positive, else the hardware's (>= 1).
[[nodiscard]] int resolve_threads(int threads);

/// Worker threads for loops whose iterations are independent: run(n, f) calls f(begin, end,
/// slot) on chunks of [0, n), slot 0 being the calling thread, which takes chunks too. The
/// caller waits only for the chunks a worker has claimed, never for a worker that has not woken
/// yet: on a loaded machine (more runnable threads than cores) a fork-join barrier would wait a
/// scheduler time slice (milliseconds) for each sleeping worker, at every colour of every sweep.
class LoopPool {
 public:
  using Body = std::function<void(std::size_t, std::size_t, std::size_t)>;

  /// Starts threads − 1 workers (the caller is the other one).
  explicit LoopPool(int threads) {
    for (int t = 1; t < threads; ++t) workers_.emplace_back([this, t] { work(std::size_t(t)); });
  }
  LoopPool(const LoopPool&) = delete;
  LoopPool& operator=(const LoopPool&) = delete;
  ~LoopPool() {
    {
      const std::lock_guard lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    for (std::thread& w : workers_) w.join();
  }

  /// Threads including the caller.
  [[nodiscard]] std::size_t size() const { return workers_.size() + 1; }

  /// f on all of [0, n), in chunks of `chunk`, on the caller and whichever workers are free.
  void run(std::size_t n, std::size_t chunk, const Body& f) {
    start(n, chunk, f);
    finish();
  }

  /// Starts f on [0, n) on the workers and returns at once, so that the caller can do other
  /// work meanwhile; finish() must follow (before the next start or run, and while f lives).
  void start(std::size_t n, std::size_t chunk, const Body& f) {
    pending_ = {};
    if (n == 0) return;
    {
      const std::lock_guard lock(mutex_);
      job_ = {&f, n, chunk, job_.generation + 1};
      pending_ = job_;
      done_.store(0, std::memory_order_relaxed);
      ticket_.store(pending_.generation << 32, std::memory_order_release);
    }
    wake_.notify_all();
  }

  /// Takes the started job's unclaimed chunks on the caller, then waits until every chunk is
  /// done. Does nothing when no job is pending.
  void finish() {
    const Job job = pending_;
    pending_ = {};
    if (job.n == 0) return;
    take_chunks(job, 0);
    for (std::size_t d; (d = done_.load(std::memory_order_acquire)) != job.n;) done_.wait(d);
  }

 private:
  /// One run: the loop body, its size and chunk, its number (the high half of ticket_).
  struct Job {
    const Body* body = nullptr;
    std::size_t n = 0, chunk = 1;
    std::uint64_t generation = 0;
  };

  /// Claims chunks of `job` until none is left; the claim is one compare-exchange of
  /// (generation, next index), so a worker still holding an older job claims nothing. (Node
  /// ids are 32-bit, so the index never reaches the generation bits.)
  void take_chunks(const Job& job, std::size_t slot) {
    for (;;) {
      std::uint64_t t = ticket_.load(std::memory_order_acquire);
      std::size_t begin;
      do {
        begin = std::size_t(t & 0xffffffffu);
        if ((t >> 32) != job.generation || begin >= job.n) return;
      } while (!ticket_.compare_exchange_weak(t, t + job.chunk, std::memory_order_acq_rel));
      const std::size_t end = std::min(begin + job.chunk, job.n);
      (*job.body)(begin, end, slot);
      if (done_.fetch_add(end - begin, std::memory_order_acq_rel) + (end - begin) == job.n)
        done_.notify_one();
    }
  }

  void work(std::size_t slot) {
    Job job;
    for (;;) {
      {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [&] { return stop_ || job_.generation != job.generation; });
        if (stop_) return;
        job = job_;
      }
      take_chunks(job, slot);
    }
  }

  std::vector<std::thread> workers_;
  std::mutex mutex_;  // guards job_ and stop_
  std::condition_variable wake_;
  bool stop_ = false;
  Job job_;                               // the latest run
  Job pending_;                           // the started job finish() has yet to wait for
  std::atomic<std::uint64_t> ticket_{0};  // (generation << 32) | next unclaimed index
  std::atomic<std::size_t> done_{0};      // iterations of the current job finished
};

}  // namespace quadra::mesh

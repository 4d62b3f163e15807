#pragma once
// A fixed set of worker threads that run index ranges. The calling thread works too, so a
// pool of N threads uses N cores. Work is handed out in chunks from an atomic counter, which
// balances lines of very different lengths.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace fc {

// Called on the calling thread only, with the number of finished elements.
using ProgressFn = std::function<void(std::int64_t done, std::int64_t total)>;

class ThreadPool {
 public:
  explicit ThreadPool(unsigned threads);  // 0: one per hardware thread
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  unsigned threads() const { return unsigned(workers_.size()) + 1; }

  // Runs body(begin, end) over [0, n) in chunks of `grain`, returning when all are done.
  // Not reentrant: body must not call run() on the same pool.
  void run(std::int64_t n, std::int64_t grain,
           const std::function<void(std::int64_t, std::int64_t)>& body,
           const ProgressFn& progress = {});

 private:
  struct Job {
    const std::function<void(std::int64_t, std::int64_t)>* body = nullptr;
    std::int64_t n = 0, grain = 1;
  };
  void worker_loop();
  void work_on(const Job& job);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::uint64_t generation_ = 0;
  bool stopping_ = false;
  int busy_workers_ = 0;

  Job job_;  // the job in progress; n == 0 when idle
  std::atomic<std::int64_t> next_{0}, finished_{0};
};

}  // namespace fc

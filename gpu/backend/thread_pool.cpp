#include "gpu/backend/thread_pool.h"

#include <algorithm>
#include <chrono>

namespace fc {

ThreadPool::ThreadPool(unsigned threads) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  for (unsigned i = 1; i < threads; ++i) workers_.emplace_back([this] { worker_loop(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void ThreadPool::work_on(const Job& job) {
  for (;;) {
    const std::int64_t begin = next_.fetch_add(job.grain, std::memory_order_relaxed);
    if (begin >= job.n) return;
    const std::int64_t end = std::min(job.n, begin + job.grain);
    (*job.body)(begin, end);
    finished_.fetch_add(end - begin, std::memory_order_relaxed);
  }
}

void ThreadPool::worker_loop() {
  std::uint64_t seen = 0;
  Job job;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
      job = job_;  // copied under the lock: run() never changes it while a worker is busy
      ++busy_workers_;
    }
    work_on(job);
    {
      std::lock_guard lock(mutex_);
      --busy_workers_;
    }
    done_.notify_all();
  }
}

void ThreadPool::run(std::int64_t n, std::int64_t grain,
                     const std::function<void(std::int64_t, std::int64_t)>& body,
                     const ProgressFn& progress) {
  if (n <= 0) return;
  grain = std::max<std::int64_t>(1, grain);
  {
    std::unique_lock lock(mutex_);
    // A worker that woke late for the previous job may still be leaving it.
    done_.wait(lock, [&] { return busy_workers_ == 0; });
    job_ = Job{&body, n, grain};
    next_.store(0);
    finished_.store(0);
    ++generation_;
  }
  wake_.notify_all();
  const Job job{&body, n, grain};
  if (!progress) {
    work_on(job);
  } else {
    // The calling thread works chunk by chunk and reports between chunks, so the callback
    // never runs concurrently with itself.
    auto last = std::chrono::steady_clock::now();
    for (;;) {
      const std::int64_t begin = next_.fetch_add(grain, std::memory_order_relaxed);
      if (begin >= n) break;
      const std::int64_t end = std::min(n, begin + grain);
      body(begin, end);
      finished_.fetch_add(end - begin, std::memory_order_relaxed);
      const auto now = std::chrono::steady_clock::now();
      if (now - last > std::chrono::milliseconds(100)) {
        progress(finished_.load(std::memory_order_relaxed), n);
        last = now;
      }
    }
  }
  {
    std::unique_lock lock(mutex_);
    // Wait until every worker has left the job (finished_ == n alone is not enough: a worker
    // may still be between its last fetch_add and leaving).
    done_.wait(lock, [&] { return busy_workers_ == 0 && finished_.load() == n; });
    job_ = Job{};
  }
  if (progress) progress(n, n);
}

}  // namespace fc

#pragma once
// Where a stage runs. The CPU backend (always built) owns a thread pool; stages take a
// Backend& and dispatch on kind() (CUDA joins as a second kind in its own issue).
#include <cstdint>
#include <memory>
#include <string_view>

#include "gpu/backend/thread_pool.h"

namespace fc {

enum class BackendKind { Cpu };

class Backend {
 public:
  static Backend cpu(unsigned threads = 0);  // 0: all hardware threads

  BackendKind kind() const { return kind_; }
  unsigned threads() const { return pool_->threads(); }
  ThreadPool& pool() const { return *pool_; }

 private:
  Backend(BackendKind k, std::unique_ptr<ThreadPool> p) : kind_(k), pool_(std::move(p)) {}
  BackendKind kind_;
  std::unique_ptr<ThreadPool> pool_;
};

// Runs f(i) for i in [0, n) on the backend. f is copied by value into the loop, as a CUDA
// launch would (STYLE.md: capture only what the body needs).
template <class F>
void parallel_for(const Backend& b, std::int64_t n, std::int64_t grain, F f,
                  const ProgressFn& progress = {}) {
  b.pool().run(
      n, grain,
      [f](std::int64_t begin, std::int64_t end) {
        for (std::int64_t i = begin; i < end; ++i) f(i);
      },
      progress);
}

// Exclusive prefix sum of counts into offsets (size counts.size() + 1); returns the total.
std::uint64_t exclusive_scan(const std::uint32_t* counts, std::size_t n, std::uint32_t* offsets);

}  // namespace fc

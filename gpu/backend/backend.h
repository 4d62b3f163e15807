#pragma once
// Where a stage runs. Every backend owns a CPU thread pool; the CUDA backend (gpu/cuda/, built
// when nvcc is found) adds a device, and the stages that have a CUDA form use it there and fall
// back to the pool, with a message, where it fails (unless CUDA was asked for by name).
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

#include "gpu/backend/thread_pool.h"

namespace fc {

enum class BackendKind { Cpu, Cuda };

// What the command line asks for: `--backend cpu|cuda|auto`.
enum class BackendChoice { Cpu, Cuda, Auto };

struct BackendOptions {
  BackendChoice choice = BackendChoice::Auto;
  unsigned threads = 0;  // CPU worker threads (0: all cores)
  bool simd = true;      // the CPU stages' AVX2 forms where the CPU has AVX2 (`--simd off`: the portable ones)
};

// A CUDA call or kernel that failed (no device, out of memory, a launch error): the message
// names the stage and CUDA's own words.
class CudaError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CudaContext;  // gpu/cuda/cuda_context.h: the device and its reusable buffers

class Backend {
 public:
  static Backend cpu(unsigned threads = 0, bool simd = true);  // 0: all hardware threads
  // Cpu: the thread pool. Cuda: the first CUDA device, or CudaError saying why there is none.
  // Auto: CUDA where a device is present, else the CPU; `note()` says which and why.
  static Backend create(const BackendOptions& options);
  // The CUDA backend on `context` (Backend::create makes one for the first device; tests make
  // their own to limit its memory).
  static Backend on_cuda(std::shared_ptr<CudaContext> context, unsigned threads, bool required, bool simd = true);

  BackendKind kind() const { return kind_; }
  unsigned threads() const { return pool_->threads(); }
  ThreadPool& pool() const { return *pool_; }
  // True when the CPU stages that have an AVX2 form use it: asked for (BackendOptions::simd),
  // built for (x86-64 with GCC) and present on this CPU.
  bool avx2() const { return avx2_; }
  CudaContext* cuda() const { return cuda_.get(); }  // null on the CPU backend
  // True when CUDA was asked for by name: a failing CUDA stage is an error, not a fallback.
  bool cuda_required() const { return cuda_required_; }
  // One line for the terminal: "cuda: NVIDIA H100 80GB HBM3 (sm_90, 79.1 GiB)" or
  // "cpu: 2 threads (no CUDA device: ...)".
  const std::string& note() const { return note_; }
  const std::string& device() const { return device_; }  // the CUDA device's name; "" on the CPU
  std::string_view name() const { return kind_ == BackendKind::Cuda ? "cuda" : "cpu"; }

 private:
  Backend(BackendKind k, std::unique_ptr<ThreadPool> p) : kind_(k), pool_(std::move(p)) {}
  BackendKind kind_;
  std::unique_ptr<ThreadPool> pool_;
  std::shared_ptr<CudaContext> cuda_;
  bool cuda_required_ = false;
  bool avx2_ = false;
  std::string note_, device_;
};

// Tells the terminal that a stage's CUDA form failed and it runs on the CPU instead.
void report_cuda_fallback(std::string_view stage, std::string_view why);

// A stage with a CUDA form: `on_cuda(CudaContext&)` on the CUDA backend, `on_cpu()` otherwise
// and, with a message on stderr, where the CUDA form fails and CUDA was not required.
template <class OnCuda, class OnCpu>
auto run_stage(const Backend& b, std::string_view stage, OnCuda&& on_cuda, OnCpu&& on_cpu) {
  if (CudaContext* cuda = b.cuda()) {
    try {
      return on_cuda(*cuda);
    } catch (const CudaError& e) {
      if (b.cuda_required()) throw;
      report_cuda_fallback(stage, e.what());
    }
  }
  return on_cpu();
}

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

#include "gpu/backend/backend.h"

#include <cstdio>
#include <stdexcept>

#if FLOWCAVE_HAS_CUDA
#include "gpu/cuda/cuda_context.h"
#endif

namespace fc {

namespace {
bool cpu_has_avx2() {
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}
}  // namespace

Backend Backend::cpu(unsigned threads, bool simd) {
  Backend b(BackendKind::Cpu, std::make_unique<ThreadPool>(threads));
  b.avx2_ = simd && cpu_has_avx2();
  b.note_ = "cpu: " + std::to_string(b.threads()) + " threads" + (b.avx2_ ? ", avx2" : "");
  return b;
}

Backend Backend::on_cuda(std::shared_ptr<CudaContext> context, unsigned threads, bool required, bool simd) {
  Backend b = cpu(threads, simd);
  b.kind_ = BackendKind::Cuda;
  b.cuda_ = std::move(context);
  b.cuda_required_ = required;
  b.note_ = "cuda, with " + b.note_;
  return b;
}

Backend Backend::create(const BackendOptions& options) {
  if (options.choice == BackendChoice::Cpu) return cpu(options.threads, options.simd);
#if FLOWCAVE_HAS_CUDA
  std::string why;
  if (std::optional<CudaDeviceInfo> device = find_cuda_device(why)) {
    const std::string name = device->name, described = describe(*device);
    Backend b = on_cuda(std::make_shared<CudaContext>(std::move(*device)), options.threads, options.choice == BackendChoice::Cuda, options.simd);
    b.device_ = name;
    b.note_ = "cuda: " + described + ", with cpu: " + std::to_string(b.threads()) + " threads" + (b.avx2_ ? ", avx2" : "");
    return b;
  }
  why = "no CUDA device: " + why;
#else
  const std::string why = "this flowcave was built without CUDA (CMake found no nvcc, or FLOWCAVE_CUDA was off)";
#endif
  if (options.choice == BackendChoice::Cuda) throw CudaError("--backend cuda: " + why);
  Backend b = cpu(options.threads, options.simd);
  b.note_ += " (" + why + ")";
  return b;
}

void report_cuda_fallback(std::string_view stage, std::string_view why) {
  std::fprintf(stderr, "flowcave: %.*s on CUDA failed (%.*s); running it on the CPU\n", int(stage.size()), stage.data(), int(why.size()), why.data());
}

std::uint64_t exclusive_scan(const std::uint32_t* counts, std::size_t n, std::uint32_t* offsets) {
  std::uint64_t sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    offsets[i] = std::uint32_t(sum);
    sum += counts[i];
    if (sum > 0xffffffffull) throw std::length_error("more than 2^32 vertices in one line set");
  }
  offsets[n] = std::uint32_t(sum);
  return sum;
}

}  // namespace fc

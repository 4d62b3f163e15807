#pragma once
// The CUDA backend's device and the device memory it keeps between runs (a live session reruns
// its stages on every edit: their buffers are allocated once, at their largest size so far).
// A plain C++ header: the host code that holds a Backend never sees CUDA's.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace fc {

struct CudaDeviceInfo {
  int ordinal = 0;
  std::string name;
  std::size_t memory = 0;  // bytes
  int major = 0, minor = 0;  // compute capability
};

// The first CUDA device, or nothing and `why_not` in CUDA's words (no driver, no device).
std::optional<CudaDeviceInfo> find_cuda_device(std::string& why_not);
// "NVIDIA H100 80GB HBM3 (sm_90, 79.1 GiB)".
std::string describe(const CudaDeviceInfo& device);

class CudaContext {
 public:
  explicit CudaContext(CudaDeviceInfo device);
  ~CudaContext();
  CudaContext(const CudaContext&) = delete;
  CudaContext& operator=(const CudaContext&) = delete;

  const CudaDeviceInfo& device() const { return device_; }
  // Device memory of at least `bytes` under `name`, the same block on the next call unless it
  // must grow (then the old one is freed: its contents are not kept). Throws CudaError when the
  // device is out of memory.
  void* buffer(std::string_view name, std::size_t bytes);
  std::size_t reserved_bytes() const;
  // At most this much in the buffers together: past it, buffer() throws CudaError as an
  // exhausted device would (a share of a device that others use too; tests: 0 makes every CUDA
  // stage fail, to check that it falls back to the CPU).
  void limit_memory(std::size_t bytes) { limit_ = bytes; }

 private:
  struct Buffers;
  CudaDeviceInfo device_;
  std::unique_ptr<Buffers> buffers_;
  std::size_t limit_ = ~std::size_t(0);
};

}  // namespace fc

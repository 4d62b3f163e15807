#pragma once
// CUDA runtime results turned into CudaError (gpu/backend/backend.h), naming what failed, and
// the launch shape every one-thread-per-element kernel uses.
#include <cstdint>
#include <string>

#include <cuda_runtime.h>

#include "gpu/backend/backend.h"
#include "gpu/cuda/cuda_context.h"

namespace fc {

inline void cuda_check(cudaError_t result, const char* what) {
  if (result != cudaSuccess) {
    cudaGetLastError();  // clear a non-sticky error so that the CPU fallback starts clean
    throw CudaError(std::string(what) + ": " + cudaGetErrorString(result));
  }
}

// After a launch: its own error (a bad configuration) and, once it has run, the kernel's.
inline void cuda_check_kernel(const char* what) {
  cuda_check(cudaGetLastError(), what);
  cuda_check(cudaDeviceSynchronize(), what);
}

inline constexpr int kThreadsPerBlock = 128;
inline unsigned blocks_for(std::int64_t n) { return unsigned((n + kThreadsPerBlock - 1) / kThreadsPerBlock); }

// A typed view of CudaContext::buffer: room for `count` elements (at least one).
template <class T>
T* device_array(CudaContext& cuda, const char* name, std::size_t count) {
  return static_cast<T*>(cuda.buffer(name, (count ? count : 1) * sizeof(T)));
}

// `count` elements copied to the device buffer `name`.
template <class T>
T* upload(CudaContext& cuda, const char* name, const T* host, std::size_t count) {
  T* device = device_array<T>(cuda, name, count);
  if (count) cuda_check(cudaMemcpy(device, host, count * sizeof(T), cudaMemcpyHostToDevice), name);
  return device;
}

template <class T>
void download(T* host, const T* device, std::size_t count, const char* what) {
  if (count) cuda_check(cudaMemcpy(host, device, count * sizeof(T), cudaMemcpyDeviceToHost), what);
}

}  // namespace fc

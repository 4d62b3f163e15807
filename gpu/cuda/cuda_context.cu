#include "gpu/cuda/cuda_context.h"

#include <cstdio>
#include <map>

#include "gpu/cuda/cuda_check.h"

namespace fc {

std::optional<CudaDeviceInfo> find_cuda_device(std::string& why_not) {
  int count = 0;
  if (const cudaError_t e = cudaGetDeviceCount(&count); e != cudaSuccess) {
    cudaGetLastError();
    why_not = cudaGetErrorString(e);
    return std::nullopt;
  }
  if (count == 0) {
    why_not = "the driver reports no device";
    return std::nullopt;
  }
  cudaDeviceProp p{};
  if (const cudaError_t e = cudaGetDeviceProperties(&p, 0); e != cudaSuccess) {
    why_not = std::string("cudaGetDeviceProperties: ") + cudaGetErrorString(e);
    return std::nullopt;
  }
  if (const cudaError_t e = cudaSetDevice(0); e != cudaSuccess) {
    why_not = std::string("cudaSetDevice: ") + cudaGetErrorString(e);
    return std::nullopt;
  }
  return CudaDeviceInfo{0, p.name, p.totalGlobalMem, p.major, p.minor};
}

std::string describe(const CudaDeviceInfo& d) {
  char text[160];
  std::snprintf(text, sizeof text, "%s (sm_%d%d, %.1f GiB)", d.name.c_str(), d.major, d.minor, double(d.memory) / double(1ull << 30));
  return text;
}

namespace {
std::string size_text(std::size_t bytes) {
  char text[32];
  if (bytes < (std::size_t(1) << 20)) std::snprintf(text, sizeof text, "%zu bytes", bytes);
  else std::snprintf(text, sizeof text, "%.1f MiB", double(bytes) / double(1 << 20));
  return text;
}
}  // namespace

struct CudaContext::Buffers {
  struct Block {
    void* data = nullptr;
    std::size_t bytes = 0;
  };
  std::map<std::string, Block, std::less<>> blocks;
};

CudaContext::CudaContext(CudaDeviceInfo device) : device_(std::move(device)), buffers_(std::make_unique<Buffers>()) {}

CudaContext::~CudaContext() {
  for (auto& [name, block] : buffers_->blocks) cudaFree(block.data);
}

void* CudaContext::buffer(std::string_view name, std::size_t bytes) {
  auto it = buffers_->blocks.find(name);
  if (it == buffers_->blocks.end()) it = buffers_->blocks.emplace(std::string(name), Buffers::Block{}).first;
  Buffers::Block& block = it->second;
  if (block.bytes >= bytes) return block.data;
  cudaFree(block.data);
  block = {};
  if (reserved_bytes() + bytes > limit_)
    throw CudaError("allocating " + size_text(bytes) + " for " + std::string(name) + ": over this context's limit of " + size_text(limit_));
  void* data = nullptr;
  cuda_check(cudaMalloc(&data, bytes), ("allocating " + size_text(bytes) + " for " + std::string(name)).c_str());
  block = {data, bytes};
  return data;
}

std::size_t CudaContext::reserved_bytes() const {
  std::size_t sum = 0;
  for (const auto& [name, block] : buffers_->blocks) sum += block.bytes;
  return sum;
}

}  // namespace fc

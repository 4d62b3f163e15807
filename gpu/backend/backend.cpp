#include "gpu/backend/backend.h"

#include <stdexcept>

namespace fc {

Backend Backend::cpu(unsigned threads) {
  return Backend(BackendKind::Cpu, std::make_unique<ThreadPool>(threads));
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

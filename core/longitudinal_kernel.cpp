#include "core/longitudinal_kernel.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace fc {

void validate(const LongitudinalKernel& k) {
  if (k.shape == KernelShape::Ramps && k.ramps < 1) throw std::invalid_argument("kernel: ramps must be at least 1");
  if (k.shape == KernelShape::Table) {
    if (k.table.size() < 2) throw std::invalid_argument("kernel: a table needs at least 2 values");
    for (std::size_t i = 0; i < k.table.size(); ++i)
      if (!std::isfinite(k.table[i])) throw std::invalid_argument("kernel: table value " + std::to_string(i) + " is not finite");
  }
  if (!(k.floor >= 0.f && k.floor <= 1.f)) throw std::invalid_argument("kernel: floor must be in [0, 1]");
}

std::vector<float> sample_kernel(const LongitudinalKernel& k, int size) {
  validate(k);
  if (size < 2) throw std::invalid_argument("kernel: need at least 2 samples");
  std::vector<float> out(static_cast<std::size_t>(size));
  for (int i = 0; i < size; ++i) {
    const float t = float(i) / float(size - 1);
    float v = 1.f;
    switch (k.shape) {
      case KernelShape::Constant: v = 1.f; break;
      case KernelShape::Ramp: v = t; break;
      case KernelShape::Ramps: {
        // The last sample of each ramp reaches 1; the next starts again from 0.
        const float x = t * float(k.ramps);
        v = t >= 1.f ? 1.f : x - std::floor(x);
        break;
      }
      case KernelShape::Triangle: v = 1.f - std::fabs(2.f * t - 1.f); break;
      case KernelShape::Table: {
        const float x = t * float(k.table.size() - 1);
        const std::size_t j = std::min(std::size_t(x), k.table.size() - 2);
        v = k.table[j] + (x - float(j)) * (k.table[j + 1] - k.table[j]);
        break;
      }
    }
    out[std::size_t(i)] = k.floor + (1.f - k.floor) * v;
  }
  return out;
}

}  // namespace fc

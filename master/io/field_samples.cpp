#include "master/io/field_samples.h"

#include <cmath>
#include <algorithm>
#include <limits>

#include "master/io/input_error.h"

namespace fc {

void check_samples(const std::filesystem::path& file, std::size_t line, const std::string& array, VectorField& f,
                   const FieldReadOptions& options) {
  const std::size_t nx = std::size_t(f.dims.x), ny = std::size_t(f.dims.y);
  for (std::size_t i = 0; i < f.samples.size(); ++i) {
    glm::vec3& s = f.samples[i];
    if (std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.z)) continue;
    if (std::isinf(s.x) || std::isinf(s.y) || std::isinf(s.z)) {
      const std::string m = "array '" + array + "' has an infinite value at tuple " + std::to_string(i) + " (grid index " +
                            std::to_string(i % nx) + "," + std::to_string(i / nx % ny) + "," + std::to_string(i / (nx * ny)) + ")";
      if (line) throw InputError(file, line, m);
      throw InputError(file, m);
    }
    s = options.nan_as_zero ? glm::vec3(0.f) : glm::vec3(std::numeric_limits<float>::quiet_NaN());
  }
}

std::size_t nan_sample_count(const VectorField& f) {
  std::size_t n = 0;
  for (const glm::vec3& s : f.samples) n += std::isnan(s.x) || std::isnan(s.y) || std::isnan(s.z);
  return n;
}

}  // namespace fc

namespace fc {

std::vector<glm::vec3> cell_to_point_average(glm::ivec3 d, const std::vector<glm::vec3>& cells) {
  const glm::ivec3 c = d - 1;
  std::vector<glm::vec3> out(sample_count(d), glm::vec3(std::numeric_limits<float>::quiet_NaN()));
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x) {
        glm::vec3 sum(0.f);
        int n = 0;
        for (int cz = std::max(z - 1, 0); cz <= std::min(z, c.z - 1); ++cz)
          for (int cy = std::max(y - 1, 0); cy <= std::min(y, c.y - 1); ++cy)
            for (int cx = std::max(x - 1, 0); cx <= std::min(x, c.x - 1); ++cx) {
              const glm::vec3 v = cells[std::size_t(cx) + std::size_t(c.x) * (std::size_t(cy) + std::size_t(c.y) * std::size_t(cz))];
              if (std::isnan(v.x) || std::isnan(v.y) || std::isnan(v.z)) continue;
              sum += v;
              ++n;
            }
        if (n) out[std::size_t(x) + std::size_t(d.x) * (std::size_t(y) + std::size_t(d.y) * std::size_t(z))] = sum / float(n);
      }
  return out;
}

}  // namespace fc

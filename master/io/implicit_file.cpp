#include "master/io/implicit_file.h"

#include <vector>

#include "master/io/vti.h"

namespace fc {

void write_implicit_vti(const std::filesystem::path& path, const ImplicitVolume& vol) {
  const std::size_t n = vol.samples();
  std::vector<float> u(n), v(n);
  for (std::size_t i = 0; i < n; ++i) u[i] = from_unorm16(vol.u[i]), v[i] = from_unorm16(vol.v[i]);
  std::vector<VtiArray> arrays{{"f", VtiType::UInt8, 1, vol.surface.data(), n},
                               {"u", VtiType::Float32, 1, u.data(), n * sizeof(float)},
                               {"v", VtiType::Float32, 1, v.data(), n * sizeof(float)},
                               {"t", VtiType::Float32, 1, vol.time.data(), n * sizeof(float)},
                               {"flag", VtiType::UInt8, 1, vol.flag.data(), n}};
  if (!vol.max_speed.empty()) arrays.push_back({"max_speed", VtiType::Float32, 1, vol.max_speed.data(), n * sizeof(float)});
  if (!vol.mean.empty()) arrays.push_back({"mean_" + vol.mean_of, VtiType::Float32, 1, vol.mean.data(), n * sizeof(float)});
  write_vti_arrays(path, VtiGrid{vol.dims, vol.origin, vol.spacing}, arrays);
}

}  // namespace fc

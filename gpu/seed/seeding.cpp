#include "gpu/seed/seeding.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace fc {

glm::ivec3 stratified_grid(const Box& box, std::size_t count) {
  if (count == 0) return glm::ivec3(0);
  glm::vec3 ext = glm::max(box.size(), glm::vec3(0.f));
  const float maxe = std::max({ext.x, ext.y, ext.z});
  if (!(maxe > 0.f)) return glm::ivec3(1, 1, int(std::min<std::size_t>(count, 1)));
  // Flat axes get one stratum; the others share count by extent.
  ext = glm::max(ext, glm::vec3(maxe * 1e-6f));
  const float cell = std::cbrt(ext.x * ext.y * ext.z / float(count));
  glm::ivec3 k = glm::max(glm::ivec3(glm::floor(ext / cell)), glm::ivec3(1));
  auto product = [&] { return std::size_t(k.x) * std::size_t(k.y) * std::size_t(k.z); };
  while (product() > count) {  // shrink the axis with the most strata per extent
    int a = 0;
    for (int i = 1; i < 3; ++i)
      if (float(k[i]) / ext[i] > float(k[a]) / ext[a] && k[i] > 1) a = i;
    if (k[a] == 1) break;
    --k[a];
  }
  for (bool grew = true; grew;) {  // grow while it still fits: fewer leftovers
    grew = false;
    int order[3] = {0, 1, 2};
    std::sort(order, order + 3, [&](int a, int b) { return float(k[a]) / ext[a] < float(k[b]) / ext[b]; });
    for (int a : order) {
      ++k[a];
      if (product() <= count) {
        grew = true;
        break;
      }
      --k[a];
    }
  }
  return k;
}

std::vector<glm::vec3> seed_stratified(const Box& box, std::size_t count, std::uint64_t seed) {
  std::vector<glm::vec3> out;
  if (count == 0) return out;
  const glm::ivec3 k = stratified_grid(box, count);
  const std::size_t strata = std::size_t(k.x) * k.y * k.z;
  out.reserve(count);
  const glm::vec3 cell = box.size() / glm::vec3(k);
  SplitMix64 rng{seed};
  auto point_in = [&](std::size_t s) {
    const std::size_t ix = s % k.x, iy = (s / k.x) % k.y, iz = s / (std::size_t(k.x) * k.y);
    const glm::vec3 j(rng.uniform(), rng.uniform(), rng.uniform());
    return box.lower + (glm::vec3(float(ix), float(iy), float(iz)) + j) * cell;
  };
  for (std::size_t s = 0; s < strata; ++s) out.push_back(point_in(s));
  // Leftovers: a partial Fisher-Yates shuffle picks distinct strata.
  std::vector<std::size_t> pick(strata);
  std::iota(pick.begin(), pick.end(), std::size_t(0));
  for (std::size_t i = 0; i < count - strata; ++i) {
    const std::size_t j = i + std::size_t(rng.next() % (strata - i));
    std::swap(pick[i], pick[j]);
    out.push_back(point_in(pick[i]));
  }
  return out;
}

std::vector<glm::vec3> seed_line_rake(glm::vec3 from, glm::vec3 to, std::size_t count) {
  std::vector<glm::vec3> out;
  if (count == 1) out.push_back(0.5f * (from + to));
  for (std::size_t i = 0; i < count && count > 1; ++i) {
    out.push_back(from + (to - from) * (float(i) / float(count - 1)));
  }
  return out;
}

std::vector<glm::vec3> seed_plane_rake(glm::vec3 origin, glm::vec3 u, glm::vec3 v, int nu, int nv) {
  if (nu < 0 || nv < 0) throw std::invalid_argument("plane rake resolution must not be negative");
  std::vector<glm::vec3> out;
  out.reserve(std::size_t(nu) * std::size_t(nv));
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i)
      out.push_back(origin + u * ((float(i) + 0.5f) / float(nu)) + v * ((float(j) + 0.5f) / float(nv)));
  return out;
}

}  // namespace fc

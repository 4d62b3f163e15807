#include "gpu/seed/seeding.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace fc {

glm::ivec3 stratified_grid(const Box& box, std::size_t count) {
  if (count == 0) return glm::ivec3(0);
  const glm::vec3 size = box.size();
  if (!std::isfinite(size.x) || !std::isfinite(size.y) || !std::isfinite(size.z) || !std::isfinite(box.lower.x + box.lower.y + box.lower.z)) {
    throw std::invalid_argument("seed box is not finite");
  }
  // In double: a box thin in one axis (a plane region) or a very anisotropic grid must not
  // overflow the strata count or divide by zero.
  glm::dvec3 ext = glm::max(glm::dvec3(size), glm::dvec3(0.0));
  const double maxe = std::max({ext.x, ext.y, ext.z});
  if (!(maxe > 0.0)) return glm::ivec3(1);  // a point: one stratum
  // Flat axes get one stratum; the others share count by extent.
  bool flat[3];
  double volume = 1.0;
  int open_axes = 0;
  for (int a = 0; a < 3; ++a) {
    flat[a] = ext[a] <= maxe * 1e-6;
    if (!flat[a]) volume *= ext[a], ++open_axes;
  }
  const double cell = std::pow(volume / double(count), 1.0 / double(open_axes));
  glm::ivec3 k(1);
  for (int a = 0; a < 3; ++a)
    if (!flat[a]) k[a] = int(std::clamp(std::floor(ext[a] / cell), 1.0, double(std::min<std::size_t>(count, 1u << 30))));
  ext = glm::max(ext, glm::dvec3(maxe * 1e-6));
  auto product = [&] { return std::uint64_t(k.x) * std::uint64_t(k.y) * std::uint64_t(k.z); };
  while (product() > count) {  // shrink the axis with the most strata per extent
    int a = -1;
    for (int i = 0; i < 3; ++i)
      if (k[i] > 1 && (a < 0 || double(k[i]) / ext[i] > double(k[a]) / ext[a])) a = i;
    if (a < 0) break;
    --k[a];
  }
  for (bool grew = true; grew;) {  // grow while it still fits: fewer leftovers
    grew = false;
    int order[3] = {0, 1, 2};
    std::sort(order, order + 3, [&](int a, int b) { return double(k[a]) / ext[a] < double(k[b]) / ext[b]; });
    for (int a : order) {
      if (flat[a]) continue;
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
  const std::size_t strata = std::size_t(k.x) * std::size_t(k.y) * std::size_t(k.z);
  out.reserve(count);
  const glm::vec3 cell = box.size() / glm::vec3(k);
  SplitMix64 rng{seed};
  auto point_in = [&](std::size_t s) {
    const std::size_t ix = s % std::size_t(k.x), iy = (s / std::size_t(k.x)) % std::size_t(k.y), iz = s / (std::size_t(k.x) * std::size_t(k.y));
    const glm::vec3 j(rng.uniform(), rng.uniform(), rng.uniform());
    return glm::clamp(box.lower + (glm::vec3(float(ix), float(iy), float(iz)) + j) * cell, box.lower, box.upper);
  };
  for (std::size_t s = 0; s < strata; ++s) out.push_back(point_in(s));
  // Leftovers: a partial Fisher-Yates shuffle picks distinct strata (a new shuffle for each
  // pass when there are more leftovers than strata, as in a flat or point-like box).
  std::vector<std::size_t> pick(strata);
  std::iota(pick.begin(), pick.end(), std::size_t(0));
  for (std::size_t i = 0, left = count - strata; i < left; ++i) {
    const std::size_t at = i % strata;
    const std::size_t j = at + std::size_t(rng.next() % (strata - at));
    std::swap(pick[at], pick[j]);
    out.push_back(point_in(pick[at]));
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

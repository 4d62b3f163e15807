#pragma once
// Seed placement: where integral lines start. All placements are deterministic: the same
// parameters and seed number give the same points on every machine (the generator is our own,
// not std::'s implementation-defined distributions).
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/common.hpp>
#include <glm/ext/vector_int3.hpp>

#include "core/vector_field.h"

namespace fc {

// splitmix64: a small, well-mixed counter-based generator (Steele et al. 2014).
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  float uniform() { return float(next() >> 40) * (1.f / 16777216.f); }  // [0, 1)
};

// The jittered grid used for `count` seeds in `box`: strata per axis, proportional to the
// box's extent, with product <= count.
glm::ivec3 stratified_grid(const Box& box, std::size_t count);

// Stratified random seeds (jittered grid): one uniformly random point in each stratum of
// stratified_grid(box, count); the count - product seeds left over go to distinct strata
// chosen at random. So every stratum gets one or two seeds and there are exactly `count`.
std::vector<glm::vec3> seed_stratified(const Box& box, std::size_t count, std::uint64_t seed);

// `count` points evenly spaced from `from` to `to` (both included; one point: the midpoint).
std::vector<glm::vec3> seed_line_rake(glm::vec3 from, glm::vec3 to, std::size_t count);

// A nu x nv grid of points on the parallelogram origin + s*u + t*v, s,t in [0,1], cell
// centred (so a 1x1 rake is the parallelogram's centre).
std::vector<glm::vec3> seed_plane_rake(glm::vec3 origin, glm::vec3 u, glm::vec3 v, int nu, int nv);

}  // namespace fc

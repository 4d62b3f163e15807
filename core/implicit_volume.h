#pragma once
// An implicit flow volume (implicit-flow-volumes paper §3): per sample of a regular grid, the
// termination surface its backward path first hit (f), the hit's parametric coordinates on that
// surface (u, v) and the advection time (t), or why it never terminated. Stored compactly: u and
// v as 16-bit normalized integers (1/65535, finer than any inflow texture's texel), t as a
// 32-bit float (advection times span orders of magnitude near critical points), f and the flag
// as bytes: 10 bytes a sample (a 128^3 volume is 21 MB, not the 32 MB of four floats).
#include <cstdint>
#include <string>
#include <vector>

#include <glm/ext/vector_int3.hpp>
#include <glm/vec3.hpp>

#include "core/host_device.h"

namespace fc {

// Why a sample's backward path did not end on a termination surface (0: it did).
enum class ImplicitFlag : std::uint8_t {
  Terminated = 0,
  CriticalPoint = 1,  // the flow stalls: speed under the minimum, or steps that no longer move
  TimeLimit = 2,      // the advection time or step limit ran out first
  LeftDomain = 3,     // through a face of the box that is not a termination surface
  InvalidField = 4,   // a NaN or infinite velocity on the way
  Outside = 5,        // the sample itself lies outside the field's box
};
inline constexpr int kImplicitFlagCount = 6;
const char* implicit_flag_name(ImplicitFlag flag);

inline constexpr std::uint8_t kNoSurface = 255;  // f of a sample that did not terminate

struct ImplicitVolume {
  glm::ivec3 dims{0};  // samples along x, y, z (x fastest)
  glm::vec3 origin{0.f}, spacing{1.f};
  std::vector<std::uint8_t> surface;   // f: the termination surface's id, kNoSurface if none
  std::vector<std::uint8_t> flag;      // ImplicitFlag
  std::vector<std::uint16_t> u, v;     // on the surface, 0..65535 for 0..1
  std::vector<float> time;             // advection time (0 where not terminated)
  std::vector<float> max_speed;        // along the path; empty unless asked for
  std::string mean_of;                 // the scalar whose time-weighted mean along the path is `mean`
  std::vector<float> mean;             // empty unless asked for
  bool operator==(const ImplicitVolume&) const = default;

  std::size_t samples() const { return std::size_t(dims.x) * std::size_t(dims.y) * std::size_t(dims.z); }
  glm::vec3 position(std::size_t i) const {
    const std::size_t nx = std::size_t(dims.x), nxy = nx * std::size_t(dims.y);
    return origin + spacing * glm::vec3(float(i % nx), float(i / nx % std::size_t(dims.y)), float(i / nxy));
  }
};

FC_HOST_DEVICE inline std::uint16_t unorm16(float x) { return std::uint16_t(x <= 0.f ? 0.f : x >= 1.f ? 65535.f : x * 65535.f + 0.5f); }
inline float from_unorm16(std::uint16_t x) { return float(x) * (1.f / 65535.f); }

}  // namespace fc

#pragma once
// Ray picking: the line nearest a ray (the wand's, in world coordinates) among a scene's
// tubes (their ring centres) and drawn lines (their vertices), and what the scene knows of it.
// The start of interactive query: `flowcave run` reports it on the terminal.
#include <cstdint>
#include <optional>
#include <string>

#include <glm/vec3.hpp>

#include "core/line_set.h"
#include "core/scene.h"

namespace fc {

struct LinePick {
  bool drawn = false;         // a drawn line (Scene::lines) or a tube (Scene::surfaces)
  std::size_t surface = 0;    // index into those
  std::uint32_t line = 0;     // the line's index in that surface's lines
  glm::vec3 point{0.f};       // its nearest point to the ray
  float distance = 0.f;       // from the ray
  float along = 0.f;          // along the ray, from its origin
  float value = 0.f;          // the normalized colour value there
};

// The nearest line point within `max_distance` of the ray (in front of its origin), or none.
std::optional<LinePick> pick_nearest_line(const Scene& scene, const glm::vec3& origin, const glm::vec3& direction, float max_distance);

// One line for the terminal; `lines` adds the line attributes when the surface holds the lines
// as they are numbered there (no focus split).
std::string describe_pick(const LinePick& pick, const LineSet* lines);

}  // namespace fc

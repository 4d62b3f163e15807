#pragma once
// Versioned, checksummed byte images of core objects, for the geometry cache and the
// broadcast to renderers. Layout: magic (4 bytes), format version (u32), payload size (u64),
// payload checksum (u64, checksum64), payload.
#include <cstddef>
#include <span>
#include <vector>

#include "core/bytes.h"
#include "core/line_set.h"
#include "core/scene.h"
#include "core/scene_style.h"
#include "core/vector_field.h"

namespace fc {

inline constexpr std::uint32_t kSerializationVersion = 12;  // 12: the implicit volume's mean along paths; 2: directional line AO; 3: arc length; 4: AO opacity; 5: illuminated lines; 6: domain; 7: colormap points; 8: flow surfaces, stripes, the implicit volume and inflow textures; 9: the volume look (animation table, release age, dual texture); 10: closed meshes and their chunks; 11: value ranges and windows (colour legends)

std::vector<std::byte> serialize(const VectorField& f);
std::vector<std::byte> serialize(const LineSet& s);
std::vector<std::byte> serialize(const Scene& s);  // every surface, material and light
std::vector<std::byte> serialize(const SceneStyle& s);

// Both throw SerializationError for a wrong magic or version, a size or checksum mismatch,
// truncation, or contents that fail validation.
VectorField deserialize_vector_field(std::span<const std::byte> bytes);
LineSet deserialize_line_set(std::span<const std::byte> bytes);
Scene deserialize_scene(std::span<const std::byte> bytes);
SceneStyle deserialize_scene_style(std::span<const std::byte> bytes);

}  // namespace fc

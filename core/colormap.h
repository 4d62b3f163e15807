#pragma once
// Colour maps for transfer functions: viridis, magma, coolwarm, grey, as linear RGB tables.
// Each is a few published anchor colours (sRGB) interpolated in sRGB and converted to linear, a
// close approximation of the full 256-entry maps.
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

namespace fc {

// `size` entries over [0,1]; throws std::invalid_argument naming the known maps.
std::vector<glm::vec3> colormap_table(std::string_view name, int size = 256);
const std::vector<std::string>& colormap_names();

}  // namespace fc

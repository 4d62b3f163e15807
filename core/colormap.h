#pragma once
// Colour maps for transfer functions, as linear RGB tables: the named ones (viridis, magma,
// coolwarm, grey: a few published anchor colours in sRGB interpolated in sRGB and converted to
// linear, a close approximation of the full 256-entry maps), and maps of control points as
// ParaView writes them (RGBPoints), interpolated in ParaView's colour spaces.
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

namespace fc {

// How a map of control points is interpolated between its points (ParaView's ColorSpace):
// RGB in sRGB, CIELAB, or Moreland's diverging Msh space, which passes through a neutral
// white between two saturated colours of distant hues.
enum class ColormapSpace { Rgb, Lab, Diverging };

// `size` entries over [0,1]; throws std::invalid_argument naming the known maps.
std::vector<glm::vec3> colormap_table(std::string_view name, int size = 256);
const std::vector<std::string>& colormap_names();
// `size` entries over [0,1] of the control points `points`: x, r, g, b quadruples (colours in
// sRGB, x rising over [0, 1]; at least two points); exact at each point. Throws
// std::invalid_argument for points that do not have that form.
std::vector<glm::vec3> colormap_table(const std::vector<float>& points, ColormapSpace space, int size = 256);
// Why `points` cannot be a colour map (empty: it can): the checks colormap_table makes.
std::string colormap_points_error(const std::vector<float>& points);
// sRGB <-> linear RGB, per channel.
float srgb_to_linear(float s);
float linear_to_srgb(float l);

}  // namespace fc

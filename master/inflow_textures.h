#pragma once
// The implicit flow volume's look as renderers draw it, made from a scene's "implicit" object
// (config/implicit_spec.h): per termination surface its inflow texture (a pattern or an image
// file, read here, then its strokes), and the volume look (core/volume_look.h: the density, the
// animation table, the release age, the dual texture).
#include <vector>

#include "core/implicit_params.h"
#include "core/inflow_texture.h"
#include "core/volume_look.h"

namespace fc {

// Throws ConfigError naming the JSON path (implicit/inflow/N/image) when an image cannot be read.
std::vector<SurfaceInflow> inflow_textures(const ImplicitParams& params);
// The texture of surface `id` among them; null when it has none.
const InflowTexture* inflow_of(const std::vector<SurfaceInflow>& inflow, std::uint8_t id);
VolumeLook volume_look(const ImplicitParams& params);

}  // namespace fc

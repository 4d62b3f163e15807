#pragma once
// An implicit flow volume on the GPU (implicit-flow-volumes paper §5): its f and (u, v) as 3D
// textures (f and the flag nearest, as R8UI; u, v as RG16, filtered; t joins them with the
// animation table, which is not drawn yet), and the
// inflow textures as one 2D array with each surface id's layer in a 256-entry table. Made once
// per scene version; the inflow textures again for each style that changes them.
#include <vector>

#include <glm/vec3.hpp>

#include "core/implicit_volume.h"
#include "core/scene_style.h"
#include "renderer/gl/gl_object.h"

namespace fc {

struct VolumeBuffers {
  GlTexture surface, uv;  // 3D
  glm::ivec3 dims{0};
  glm::vec3 origin{0.f}, spacing{1.f};
  GlTexture inflow_array, layer_of_surface;  // 2D array RGBA16F; 1D R8UI, 0: no texture, else layer + 1
  std::vector<SceneStyle::Inflow> inflow_uploaded;
  float density = 0.f;

  static VolumeBuffers upload(const ImplicitVolume& volume);
  // The style's inflow textures, unless they are the ones uploaded.
  void set_inflow(const std::vector<SceneStyle::Inflow>& inflow, float density);
  bool drawable() const { return density > 0.f && !inflow_uploaded.empty(); }
};

}  // namespace fc

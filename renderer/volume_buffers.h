#pragma once
// An implicit flow volume on the GPU (implicit-flow-volumes paper §5): its (u, v) and t as 3D
// textures (u, v as RG16 and t as R32F, filtered), made once per scene version, and per sample
// the inflow layer of its surface f with a mixed-surfaces flag (one RG8UI, nearest), made
// again when the surfaces' layers change; and its look, made again for each style that changes
// it: the inflow textures as one 2D array of 8 bits a channel (as the paper's hardware had them;
// the master paints in float), the opacity tables over t (a 1D array: the paint's, the
// detail's) and the tileable detail texture.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "core/implicit_volume.h"
#include "core/scene_style.h"
#include "renderer/gl/gl_object.h"

namespace fc {

struct VolumeBuffers {
  // Per sample the layer of its surface's inflow texture + 1 (0: none, or no surface) and
  // whether a sample within one step on any axis has another f: the march reads the layer
  // without a table lookup per sample (on llvmpipe the lookup cost a tenth of the volume frame).
  GlTexture surface_layer;
  GlTexture uv, time;  // 3D
  glm::ivec3 dims{0};
  glm::vec3 origin{0.f}, spacing{1.f};
  GlTexture inflow_array;                    // 2D array RGBA8
  std::array<std::uint8_t, 256> layer_of_surface{};  // per surface id: 0 no texture (always for 255), else its layer + 1
  std::vector<std::uint8_t> surface_mixed;          // per sample f and the mixed flag, for surface_layer
  GlTexture tables;                          // 1D array R16F: layer 0 the paint's, 1 the detail's
  GlTexture detail;                          // 2D RGBA8, repeating, mipmapped
  std::vector<SceneStyle::Inflow> inflow_uploaded;
  VolumeLook look;

  static VolumeBuffers upload(const ImplicitVolume& volume);
  // The style's inflow textures and look; only what changed is uploaded again.
  void set_look(const std::vector<SceneStyle::Inflow>& inflow, const VolumeLook& look);
  bool drawable() const { return look.density > 0.f && !inflow_uploaded.empty(); }

 private:
  void upload_surface_layers();
  void upload_tables();
  void upload_detail();
};

}  // namespace fc

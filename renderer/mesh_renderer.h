#pragma once
// Opaque rendering of an extruded Mesh into an offscreen target, captured as an Image: the
// first pass of the renderer (issue 4). The mesh is uploaded once at construction; render()
// draws it for a view. A HeadlessContext (or window context) must be current.
#include <memory>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/distance_table.h"
#include "core/mesh.h"
#include "renderer/image.h"

namespace fc {

struct View {
  int width = 640, height = 480;
  glm::mat4 view{1.f}, projection{1.f};
  glm::vec3 eye{0.f, 0.f, 1.f};
  glm::vec4 background{0.05f, 0.05f, 0.07f, 1.f};
  std::string colormap = "viridis";
  float roughness = 0.45f;
  // Transparency: Blended composites fragments "over" in draw order (exact for one layer);
  // Mboit order-independently with four power moments; Exact by depth peeling to completion
  // (the reference: as many geometry passes as layers). Opacity is volumetric (§4.2) with
  // absorption sigma per world unit (needs set_distance_table), or the constant alpha when
  // sigma is 0.
  enum class Transparency { Opaque, Blended, Mboit, Exact };
  Transparency transparency = Transparency::Opaque;
  float sigma = 0.f;
  float alpha = 1.f;
  // Transfer-function opacity over the attribute value, evenly spaced over [0,1] (at least 2
  // entries; empty: 1 everywhere). Multiplies the opacity, as does the longitudinal opacity
  // kernel stored per ring.
  std::vector<float> opacity_map;
  // Silhouette and crease outlines of the opaque geometry (§4.1).
  bool outlines = false;
  glm::vec4 outline_color{0.f, 0.f, 0.f, 1.f};
  float outline_width = 1.5f;      // pixels
  float outline_depth_jump = 0.02f;  // relative depth step that makes a silhouette
  float crease_degrees = 70.f;
};

// A perspective view of the mesh's bounding box from the -y side, slightly above.
View framing_view(const Mesh& mesh, int width, int height);

class MeshRenderer {
 public:
  explicit MeshRenderer(const Mesh& mesh);
  // The traveled-distance table of the mesh's glyphs (one layer, or a morph stack).
  void set_distance_table(const DistanceTable& table);
  ~MeshRenderer();
  MeshRenderer(const MeshRenderer&) = delete;
  MeshRenderer& operator=(const MeshRenderer&) = delete;

  // Draws into the offscreen target (sized to the view).
  void draw(const View& view);
  // The last draw, read back / copied into `framebuffer` (0: a window's) scaled to its size.
  Image capture() const;
  void blit_to(unsigned framebuffer, int width, int height) const;
  // draw + capture.
  Image render(const View& view);

 private:
  struct Gl;
  std::unique_ptr<Gl> gl_;
  std::size_t indices_ = 0;
};

}  // namespace fc

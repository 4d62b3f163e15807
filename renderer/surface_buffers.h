#pragma once
// One Surface of a Scene on the GPU: its mesh buffers, the ring data the shaders read, its
// distance table as a 3D texture, and its transfer functions. Made once per scene version.
#include <cstddef>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "core/scene.h"
#include "renderer/draw_runs.h"
#include "renderer/gl/gl_object.h"
#include "renderer/material_textures.h"

namespace fc {

// What a pass does with the back faces of a closed mesh (an open one shows both sides always).
enum class BackFaces {
  CulledWhereHidden,  // culled in the chunks whose closed pieces lie wholly beyond the near plane and
                      // cut-off; drawn elsewhere (seen from inside, or opened by either plane)
  Culled,             // culled everywhere (transparent tubes: the front face carries the whole chord)
};

struct SurfaceBuffers {
  GlVertexArray vao;
  // Exact mode (renderer/view.h View::exact): each triangle's plane (triangle_planes.comp),
  // made on first use and again every frame while width pulses move the vertices.
  mutable GlBuffer planes;
  mutable bool planes_current = false;
  // Exact mode, per view (keep_front_faces): of each chunk the view keeps, the triangles that
  // face the eye, in the chunk's own range, their planes, and a draw command per chunk; the
  // runs that cull back faces draw these, so back faces are not rasterized. Made on first use.
  mutable GlBuffer kept_chunks, front_indices, front_planes, front_commands;
  mutable GlVertexArray front_vao;
  mutable std::size_t kept_capacity = 0;  // of kept_chunks, in bytes
  mutable bool fronts_current = false;  // kept for the chunks cull_to kept last
  GlBuffer positions, normals, rings, indices, ring_data;
  MaterialTextures textures;
  GlTexture distance, layer_of_value;    // volumetric opacity; empty without a table
  float table_radius = 0.f;
  std::size_t index_count = 0;
  Material material;
  Bounds bounds;
  bool closed = false;             // Mesh::closed: back faces may be culled
  std::vector<MeshChunk> chunks;   // Mesh::chunks, for culling per view
  // The runs of triangles the current view sees (cull_to): whose back faces cannot show, and
  // the rest (nearer than the near plane or the cut-off, or of an open mesh); the whole mesh
  // until culled.
  mutable DrawRuns hidden_backs, open_backs;
  mutable std::vector<std::pair<float, std::uint32_t>> kept_;  // cull_to's chunks, by distance
  std::size_t visible_triangles() const { return (hidden_backs.indices + open_backs.indices) / 3; }

  static SurfaceBuffers upload(const Surface& surface);
  // Another material for the same geometry (a style edit): only its transfer-function
  // textures are made again. Throws for a volumetric material without a distance table.
  void set_material(const Material& material);
  // Keeps the chunks whose box meets the part of clip space `view_projection` maps to
  // `ndc` = (x0, x1, y0, y1) (a target's pixels, guard band included), near to far.
  // `cut_plane`: the depth cut-off's plane in world space (a . x + w >= 0 is kept), or 0.
  // `front_to_back`: the runs ordered by their chunks' distance, nearest first (opaque passes).
  void cull_to(const glm::mat4& view_projection, const glm::vec4& ndc, const glm::vec4& cut_plane, bool front_to_back = false) const;
  // Binds the surface's buffers and textures and sets its material uniforms on `program`
  // (current), then draws the runs the view sees; `exact`: for a program built with FC_EXACT,
  // with the triangles' planes, back faces culled by the shader.
  void draw(GLuint program, bool exact, BackFaces backs) const;
  // Exact mode: the planes, made with `planes_program` (triangle_planes.comp, its frame
  // uniforms set) unless they are current; `moving`: width pulses move the vertices.
  void update_planes(GLuint planes_program, bool moving) const;
  // Exact mode, after update_planes: the front faces of the kept chunks of a closed mesh, with
  // `front_faces_program` (front_faces.comp, its frame uniforms set); a no-op for an open one.
  void keep_front_faces(GLuint front_faces_program) const;
};

}  // namespace fc

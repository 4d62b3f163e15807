#include "renderer/surface_buffers.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include <glm/vec4.hpp>

#include "renderer/gl/upload.h"
#include "renderer/texture_units.h"

namespace fc {

namespace {

void upload_distance_table(const DistanceTable& t, SurfaceBuffers& s) {
  if (t.size < 2 || t.layers < 1 || t.distances.size() != std::size_t(t.layers) * std::size_t(t.size) * std::size_t(t.size)) {
    throw std::invalid_argument("distance table is empty or inconsistent");
  }
  s.distance = GlTexture::create_texture(GL_TEXTURE_3D);
  glTextureStorage3D(s.distance.get(), 1, GL_R32F, t.size, t.size, t.layers);
  glTextureSubImage3D(s.distance.get(), 0, 0, 0, 0, t.size, t.size, t.layers, GL_RED, GL_FLOAT, t.distances.data());
  glTextureParameteri(s.distance.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(s.distance.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(s.distance.get(), GL_TEXTURE_WRAP_S, GL_REPEAT);  // angles are periodic
  glTextureParameteri(s.distance.get(), GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTextureParameteri(s.distance.get(), GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  // Attribute value -> layer texture coordinate (layer centres), piecewise linear like lookup().
  constexpr int n = 256;
  std::vector<float> layer(n);
  for (int i = 0; i < n; ++i) {
    const float x = float(i) / float(n - 1);
    float l = 0.f;
    if (t.layers > 1 && x > t.layer_values.front()) {
      if (x >= t.layer_values.back()) {
        l = float(t.layers - 1);
      } else {
        int k = 0;
        while (k + 2 < t.layers && x >= t.layer_values[std::size_t(k) + 1]) ++k;
        l = float(k) + (x - t.layer_values[std::size_t(k)]) / (t.layer_values[std::size_t(k) + 1] - t.layer_values[std::size_t(k)]);
      }
    }
    layer[std::size_t(i)] = (l + 0.5f) / float(t.layers);
  }
  s.layer_of_value = linear_1d(GL_R32F, GL_RED, n, layer.data());
  s.table_radius = t.radius;
}

// The mesh's vertex attributes (mesh.vert: position, normal, ring) with `elements` as indices.
GlVertexArray mesh_vertex_array(const SurfaceBuffers& s, const GlBuffer& elements) {
  GlVertexArray vao = GlVertexArray::create();
  const GLuint v = vao.get();
  glVertexArrayVertexBuffer(v, 0, s.positions.get(), 0, sizeof(glm::vec3));
  glVertexArrayVertexBuffer(v, 1, s.normals.get(), 0, sizeof(glm::vec3));
  glVertexArrayVertexBuffer(v, 2, s.rings.get(), 0, 4);
  glVertexArrayAttribFormat(v, 0, 3, GL_FLOAT, GL_FALSE, 0);
  glVertexArrayAttribFormat(v, 1, 3, GL_FLOAT, GL_FALSE, 0);
  glVertexArrayAttribIFormat(v, 2, 1, GL_UNSIGNED_INT, 0);
  for (GLuint a = 0; a < 3; ++a) {
    glVertexArrayAttribBinding(v, a, a);
    glEnableVertexArrayAttrib(v, a);
  }
  glVertexArrayElementBuffer(v, elements.get());
  return vao;
}

}  // namespace

SurfaceBuffers SurfaceBuffers::upload(const Surface& surface) {
  const Mesh& mesh = surface.mesh;
  SurfaceBuffers s;
  s.material = surface.material;
  s.bounds = bounds_of(mesh);
  if (s.material.transparent && s.material.sigma > 0.f && surface.distance_table.size == 0) {
    throw std::invalid_argument("a volumetric material (sigma > 0) needs the surface's distance table");
  }
  s.positions = upload_buffer(mesh.positions.data(), mesh.positions.size() * sizeof(glm::vec3));
  s.normals = upload_buffer(mesh.normals.data(), mesh.normals.size() * sizeof(glm::vec3));
  s.rings = upload_buffer(mesh.ring_of_vertex.data(), mesh.ring_of_vertex.size() * 4);
  s.indices = upload_buffer(mesh.indices.data(), mesh.indices.size() * 4);
  std::vector<glm::vec4> packed(5 * mesh.ring_count());  // see mesh.vert
  const bool own_color = mesh.ring_color.size() == mesh.ring_count();
  const bool occlusion = mesh.ring_occlusion.size() == mesh.ring_count();
  const bool arc = mesh.ring_arc_length.size() == mesh.ring_count();
  for (std::size_t r = 0; r < mesh.ring_count(); ++r) {
    const std::array<float, 6> o = occlusion ? mesh.ring_occlusion[r] : std::array<float, 6>{};
    packed[5 * r] = glm::vec4(mesh.ring_center[r], mesh.ring_radius[r]);
    packed[5 * r + 1] = glm::vec4(mesh.ring_normal[r], mesh.ring_value[r]);
    packed[5 * r + 2] = glm::vec4(mesh.ring_binormal[r], mesh.ring_opacity[r]);
    packed[5 * r + 3] = glm::vec4(own_color ? mesh.ring_color[r] : mesh.ring_value[r], arc ? mesh.ring_arc_length[r] : 0.f, o[4], o[5]);
    packed[5 * r + 4] = glm::vec4(o[0], o[1], o[2], o[3]);
  }
  s.ring_data = upload_buffer(packed.data(), packed.size() * sizeof(glm::vec4));
  s.vao = mesh_vertex_array(s, s.indices);
  s.index_count = mesh.indices.size();
  s.closed = mesh.closed;
  s.chunks = mesh.chunks;
  if (s.index_count) s.open_backs.add(0, std::uint32_t(s.index_count));
  s.textures = MaterialTextures::upload(s.material);
  if (surface.distance_table.size) upload_distance_table(surface.distance_table, s);
  return s;
}

void SurfaceBuffers::set_material(const Material& m) {
  if (m == material) return;
  if (m.transparent && m.sigma > 0.f && !distance.get()) throw std::invalid_argument("a volumetric material (sigma > 0) needs the surface's distance table");
  MaterialTextures textures_now = MaterialTextures::upload(m);
  material = m;
  textures = std::move(textures_now);
}

void SurfaceBuffers::cull_to(const glm::mat4& vp, const glm::vec4& ndc, const glm::vec4& cut_plane, bool front_to_back) const {
  hidden_backs.clear();
  open_backs.clear();
  fronts_current = false;
  if (chunks.empty()) {
    if (index_count) open_backs.add(0, std::uint32_t(index_count));
    return;
  }
  // A box is out when it is wholly outside one plane (a plane is linear over the box).
  const std::array<glm::vec4, 6> planes = frustum_planes(vp, ndc);
  const glm::vec4& near = planes[4];
  const bool cut = cut_plane != glm::vec4(0.f);
  kept_.clear();
  for (std::size_t i = 0; i < chunks.size(); ++i) {
    const MeshChunk& c = chunks[i];
    bool in = true;
    for (const glm::vec4& p : planes) in = in && reaches(p, c.lo, c.hi);
    if (in) kept_.push_back({front_to_back ? glm::dot(near, glm::vec4(0.5f * (c.lo + c.hi), 1.f)) : 0.f, std::uint32_t(i)});
  }
  // Nearest first: the depth test then rejects hidden fragments before they are shaded.
  if (front_to_back) std::stable_sort(kept_.begin(), kept_.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [depth, i] : kept_) {
    const MeshChunk& c = chunks[i];
    const bool hidden = closed && beyond(near, c.pieces_lo, c.pieces_hi) && (!cut || beyond(cut_plane, c.pieces_lo, c.pieces_hi));
    (hidden ? hidden_backs : open_backs).add(c.first_index, c.index_count, i);
  }
}

void SurfaceBuffers::draw(GLuint prog, bool exact, BackFaces backs) const {
  glUniform1f(glGetUniformLocation(prog, "u_roughness"), material.roughness);
  glUniform1f(glGetUniformLocation(prog, "u_sigma"), material.sigma);
  glUniform1f(glGetUniformLocation(prog, "u_alpha"), material.alpha);
  glUniform1f(glGetUniformLocation(prog, "u_table_radius"), table_radius);
  glUniform1f(glGetUniformLocation(prog, "u_ao_strength"), material.ao_strength);
  glUniform1i(glGetUniformLocation(prog, "u_stripes"), textures.stripes ? material.stripes : 0);
  glUniform1i(glGetUniformLocation(prog, "u_time_stripes"), material.time_stripes);
  glUniform1f(glGetUniformLocation(prog, "u_stripe_width"), material.stripe_width);
  glUniform2fv(glGetUniformLocation(prog, "u_value_window"), 1, glm::value_ptr(material.value_window));
  textures.bind(prog);
  if (distance) {
    glBindTextureUnit(unit::kDistance, distance.get());
    glBindTextureUnit(unit::kLayerOfValue, layer_of_value.get());
  }
  glUniform1i(glGetUniformLocation(prog, "u_distance"), unit::kDistance);
  glUniform1i(glGetUniformLocation(prog, "u_layer_of_value"), unit::kLayerOfValue);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, ring_data.get());
  if (exact) {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, planes.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, indices.get());  // the MBOIT moments read corners
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, positions.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, rings.get());
  }
  glBindVertexArray(vao.get());
  const GLint cull_back = glGetUniformLocation(prog, "u_cull_back"), first_triangle = glGetUniformLocation(prog, "u_first_triangle");
  for (const DrawRuns* runs : {&hidden_backs, &open_backs}) {
    if (runs->counts.empty()) continue;
    const bool cull = closed && (backs == BackFaces::Culled || (backs == BackFaces::CulledWhereHidden && runs == &hidden_backs));
    if (exact) {
      // The rasterizer's winding test rounds like its interpolation, so the triangle's plane
      // decides: the front faces kept for this view are drawn where they are current, and the
      // shader culls by the same rule. gl_PrimitiveID starts at 0 in every draw: each run (or
      // chunk) says where it starts.
      glDisable(GL_CULL_FACE);
      glUniform1i(cull_back, cull);
      if (cull && fronts_current) {  // the chunks' front faces alone (keep_front_faces), one draw each
        glBindVertexArray(front_vao.get());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, front_planes.get());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, front_indices.get());
        glBindBuffer(GL_DRAW_INDIRECT_BUFFER, front_commands.get());
        for (const std::uint32_t c : runs->chunks) {
          glUniform1ui(first_triangle, chunks.empty() ? 0u : chunks[c].first_index / 3u);
          glDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_INT, reinterpret_cast<const void*>(std::uintptr_t(c) * 5u * sizeof(GLuint)));
        }
        glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, planes.get());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, indices.get());
        glBindVertexArray(vao.get());
        continue;
      }
      for (std::size_t r = 0; r < runs->counts.size(); ++r) {
        glUniform1ui(first_triangle, GLuint(reinterpret_cast<std::uintptr_t>(runs->offsets[r]) / 12u));
        glDrawElements(GL_TRIANGLES, runs->counts[r], GL_UNSIGNED_INT, runs->offsets[r]);
      }
    } else {
      if (cull) glEnable(GL_CULL_FACE), glCullFace(GL_BACK);
      else glDisable(GL_CULL_FACE);
      glMultiDrawElements(GL_TRIANGLES, runs->counts.data(), GL_UNSIGNED_INT, runs->offsets.data(), GLsizei(runs->counts.size()));
    }
  }
  glBindVertexArray(0);
}

void SurfaceBuffers::keep_front_faces(GLuint prog) const {
  if (!closed || index_count == 0) return;
  struct KeptChunk {
    std::uint32_t first_triangle, triangle_count, chunk, unused;
  };
  std::vector<KeptChunk> kept;  // the chunks cull_to kept (the whole mesh: one, chunk 0)
  if (chunks.empty()) kept.push_back({0, std::uint32_t(index_count / 3), 0, 0});
  for (const auto& [depth, i] : kept_) kept.push_back({chunks[i].first_index / 3u, chunks[i].index_count / 3u, i, 0});
  if (kept.empty()) return;
  if (!front_vao) {
    const std::size_t triangles = index_count / 3;
    front_indices = upload_buffer(nullptr, index_count * sizeof(std::uint32_t));
    front_planes = upload_buffer(nullptr, triangles * sizeof(glm::vec4));
    front_commands = upload_buffer(nullptr, std::max<std::size_t>(chunks.size(), 1) * 5 * sizeof(GLuint));
    front_vao = mesh_vertex_array(*this, front_indices);
  }
  fill_stream_buffer(kept_chunks, kept_capacity, kept.data(), kept.size() * sizeof(KeptChunk));
  glUseProgram(prog);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, kept_chunks.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, indices.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, front_indices.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, front_planes.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, planes.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 6, front_commands.get());
  constexpr std::size_t max_groups = 65535;
  for (std::size_t first = 0; first < kept.size(); first += max_groups) {
    glUniform1ui(glGetUniformLocation(prog, "u_first"), GLuint(first));
    glDispatchCompute(GLuint(std::min(max_groups, kept.size() - first)), 1, 1);
  }
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_ELEMENT_ARRAY_BARRIER_BIT | GL_COMMAND_BARRIER_BIT);
  fronts_current = true;
}

void SurfaceBuffers::update_planes(GLuint prog, bool moving) const {
  if (planes_current && !moving) return;
  const std::size_t triangles = index_count / 3;
  if (!planes) planes = upload_buffer(nullptr, std::max<std::size_t>(triangles, 1) * sizeof(glm::vec4));
  glUseProgram(prog);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, ring_data.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, indices.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, positions.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, rings.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, planes.get());
  glUniform1ui(glGetUniformLocation(prog, "u_triangles"), GLuint(triangles));
  constexpr std::size_t group = 64, max_groups = 65535;
  for (std::size_t first = 0; first < triangles; first += group * max_groups) {
    glUniform1ui(glGetUniformLocation(prog, "u_first"), GLuint(first));
    glDispatchCompute(GLuint(std::min(max_groups, (triangles - first + group - 1) / group)), 1, 1);
  }
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  planes_current = true;
}

}  // namespace fc

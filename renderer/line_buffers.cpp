#include "renderer/line_buffers.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <vector>

#include <glm/common.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/vec4.hpp>

#include "renderer/gl/upload.h"
#include "renderer/texture_units.h"

namespace fc {

LineBuffers LineBuffers::upload(const LineSurface& surface) {
  const LineGeometry& g = surface.lines;
  validate(g);
  validate(surface.style.shading);
  LineBuffers b;
  b.vao = GlVertexArray::create();
  b.halo_vao = GlVertexArray::create();
  const bool occlusion = g.occlusion.size() == g.positions.size();
  std::vector<glm::vec4> packed(3 * g.positions.size());  // see line.vert
  for (std::size_t i = 0; i < g.positions.size(); ++i) {
    const std::array<float, 6> o = occlusion ? g.occlusion[i] : std::array<float, 6>{};
    packed[3 * i] = glm::vec4(g.positions[i], g.arc_length[i]);
    packed[3 * i + 1] = glm::vec4(g.color_value[i], g.opacity_value[i], o[4], o[5]);
    packed[3 * i + 2] = glm::vec4(o[0], o[1], o[2], o[3]);
  }
  std::vector<std::uint32_t> starts;
  starts.reserve(g.segment_count());
  if (g.positions.size() >= (1u << 30)) throw std::invalid_argument("lines: more than 2^30 vertices");
  for (std::size_t l = 0; l < g.line_count(); ++l)
    for (std::uint32_t i = g.offsets[l]; i + 1 < g.offsets[l + 1]; ++i)  // see line.vert
      starts.push_back(i | (i == g.offsets[l] ? 0x80000000u : 0u) | (i + 2 == g.offsets[l + 1] ? 0x40000000u : 0u));
  b.segment_count = starts.size();
  for (std::size_t first = 0; first < starts.size(); first += kSegmentsPerChunk) {
    SegmentChunk c;
    c.first = std::uint32_t(first);
    c.count = std::uint32_t(std::min<std::size_t>(kSegmentsPerChunk, starts.size() - first));
    c.lo = c.hi = g.positions[starts[first] & 0x3fffffffu];
    for (std::size_t k = first; k < first + c.count; ++k)
      for (std::uint32_t i = starts[k] & 0x3fffffffu, e = i + 1; i <= e; ++i) c.lo = glm::min(c.lo, g.positions[i]), c.hi = glm::max(c.hi, g.positions[i]);
    b.chunks.push_back(c);
  }
  b.vertices = upload_buffer(packed.data(), packed.size() * sizeof(glm::vec4));
  b.segments = upload_buffer(starts.data(), starts.size() * sizeof(std::uint32_t));
  std::vector<std::uint32_t> corners(6 * starts.size());  // two triangles of four corners each
  for (std::uint32_t k = 0; k < starts.size(); ++k)
    for (std::uint32_t c = 0; c < 6; ++c) corners[6 * k + c] = 4 * k + std::array<std::uint32_t, 6>{0, 1, 2, 0, 2, 3}[c];
  b.corners = upload_buffer(corners.data(), corners.size() * sizeof(std::uint32_t));
  glVertexArrayElementBuffer(b.vao.get(), b.corners.get());
  b.set_look(surface.material, surface.style);
  b.cull_to(glm::mat4(1.f), glm::vec4(-1e30f, 1e30f, -1e30f, 1e30f), glm::vec2(0.f));  // everything
  return b;
}

void LineBuffers::cull_to(const glm::mat4& vp, const glm::vec4& ndc, const glm::vec2& ndc_per_pixel, bool front_to_back) const {
  line_runs.clear();
  halo_runs.clear();
  halo_strip_runs.clear();
  for (const bool halo : {false, true}) {
    if (halo && !has_halo()) continue;
    const float reach = 1.5f * style.width * (halo ? style.halo_ratio : 1.f);  // three half widths
    const float pixels = style.world_width ? 0.f : reach, world = style.world_width ? reach : 0.f;
    const glm::vec4 wider(ndc.x - pixels * ndc_per_pixel.x, ndc.y + pixels * ndc_per_pixel.x, ndc.z - pixels * ndc_per_pixel.y,
                          ndc.w + pixels * ndc_per_pixel.y);
    const std::array<glm::vec4, 6> planes = frustum_planes(vp, wider);
    const bool sorted = front_to_back || halo;
    kept_.clear();
    for (std::size_t i = 0; i < chunks.size(); ++i) {
      const SegmentChunk& c = chunks[i];
      const glm::vec3 lo = c.lo - world, hi = c.hi + world;
      // The side planes only: a halo is pushed back along the view ray, past the near plane
      // perhaps, and the strip shader clips segment ends at the eye itself.
      if (!(reaches(planes[0], lo, hi) && reaches(planes[1], lo, hi) && reaches(planes[2], lo, hi) && reaches(planes[3], lo, hi))) continue;
      kept_.push_back({sorted ? glm::dot(planes[4], glm::vec4(0.5f * (c.lo + c.hi), 1.f)) : 0.f, std::uint32_t(i)});
    }
    // Nearest first: the depth test then rejects hidden fragments before they are shaded. Halos
    // write depth (and opaque ones a colour) under the depth test whatever the lines' technique,
    // so theirs are sorted for transparent lines too.
    if (sorted) std::stable_sort(kept_.begin(), kept_.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [depth, i] : kept_) {
      const SegmentChunk& c = chunks[i];
      if (!halo) {
        line_runs.add(6ull * c.first, 6ull * c.count);
      } else {
        halo_runs.add(6ull * c.first, 6ull * c.count);
        halo_strip_runs.add(12ull * c.first, 12ull * c.count);
      }
    }
  }
}

void LineBuffers::set_look(const Material& m, const LineStyle& y) {
  validate(y.shading);
  const bool first = !shading.get();
  if (y.halo != HaloMode::None && !halo_corners.get()) {  // two strips of four corners each
    std::vector<std::uint32_t> halo(12 * segment_count);
    for (std::uint32_t k = 0; k < segment_count; ++k)
      for (std::uint32_t c = 0; c < 12; ++c) halo[12 * k + c] = 8 * k + std::array<std::uint32_t, 12>{0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7}[c];
    halo_corners = upload_buffer(halo.data(), halo.size() * sizeof(std::uint32_t));
    glVertexArrayElementBuffer(halo_vao.get(), halo_corners.get());
  }
  if (first || y.shading != style.shading) {
    const int n = y.shading.texture_size;
    const std::vector<glm::vec2> texels = line_shading_texture(y.shading);
    shading = GlTexture::create_texture(GL_TEXTURE_2D);
    glTextureStorage2D(shading.get(), 1, GL_RG32F, n, n);
    glTextureSubImage2D(shading.get(), 0, 0, 0, n, n, GL_RG, GL_FLOAT, texels.data());
    glTextureParameteri(shading.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(shading.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(shading.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(shading.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
  if (first || m != material) textures = MaterialTextures::upload(m);
  material = m;
  style = y;
}

void LineBuffers::draw(GLuint prog, bool halo, float scene_radius, const glm::vec4& background, bool exact) const {
  if (!segment_count) return;
  const glm::vec4 halo_color = style.halo == HaloMode::Colored ? glm::vec4(style.halo_color, 1.f) : background;
  glUniform1f(glGetUniformLocation(prog, "u_width"), style.width);
  glUniform1i(glGetUniformLocation(prog, "u_world_width"), style.world_width);
  glUniform1f(glGetUniformLocation(prog, "u_width_scale"), halo ? style.halo_ratio : 1.f);
  glUniform1f(glGetUniformLocation(prog, "u_depth_push"), halo ? style.halo_depth * scene_radius : 0.f);
  const bool strips = halo && exact;
  glUniform1i(glGetUniformLocation(prog, "u_halo_strips"), strips);
  glUniform4fv(glGetUniformLocation(prog, "u_halo_color"), 1, glm::value_ptr(halo_color));
  glUniform1f(glGetUniformLocation(prog, "u_ambient"), style.shading.ambient);
  glUniform1f(glGetUniformLocation(prog, "u_alpha"), material.alpha);
  glUniform1f(glGetUniformLocation(prog, "u_ao_strength"), material.ao_strength);
  glUniform2fv(glGetUniformLocation(prog, "u_value_window"), 1, glm::value_ptr(material.value_window));
  glUniform2fv(glGetUniformLocation(prog, "u_opacity_window"), 1, glm::value_ptr(material.opacity_window));
  textures.bind(prog);
  glBindTextureUnit(unit::kLineShading, shading.get());
  glUniform1i(glGetUniformLocation(prog, "u_shading"), unit::kLineShading);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, vertices.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, segments.get());
  const DrawRuns& runs = strips ? halo_strip_runs : halo ? halo_runs : line_runs;
  if (runs.counts.empty()) return;
  glBindVertexArray(strips ? halo_vao.get() : vao.get());
  glMultiDrawElements(GL_TRIANGLES, runs.counts.data(), GL_UNSIGNED_INT, runs.offsets.data(), GLsizei(runs.counts.size()));
  glBindVertexArray(0);
}

}  // namespace fc

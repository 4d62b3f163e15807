#include "renderer/mesh_renderer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/colormap.h"
#include "renderer/gl/gl_object.h"
#include "renderer/gl/program.h"

namespace fc {

struct MeshRenderer::Gl {
  GlProgram program, volumetric, moments, resolve, composite, outline, peel, copy;
  GlVertexArray empty_vao;  // full-screen triangle
  GlFramebuffer moment_fbo, accum_fbo;
  GlTexture b0, b, accum;
  GlFramebuffer peel_fbo;
  GlTexture peel_color, peel_depth[2];
  GlVertexArray vao;
  GlBuffer positions, normals, rings, indices, ring_data;
  GlTexture opacity_map;
  std::vector<float> opacity_values;
  GlTexture distance, layer_of_value;
  float table_radius = 0.f;
  GlTexture transfer;
  std::string transfer_name;
  // The offscreen target, resized on demand.
  GlFramebuffer fbo;
  GlTexture color, normal, depth;
  int width = 0, height = 0;
};

View framing_view(const Mesh& mesh, int width, int height) {
  glm::vec3 lo(0.f), hi(1.f);
  if (mesh.vertex_count()) {
    lo = hi = mesh.positions[0];
    for (const glm::vec3& p : mesh.positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  }
  const glm::vec3 center = 0.5f * (lo + hi);
  const float radius = std::max(0.5f * glm::length(hi - lo), 1e-6f);
  View v;
  v.width = width;
  v.height = height;
  const float fov = glm::radians(40.f);
  const float distance = radius / std::sin(0.5f * fov) * 0.8f;  // the box corners may leave the frame; the flow fills it
  v.eye = center + distance * glm::normalize(glm::vec3(0.f, -1.f, 0.45f));
  v.view = glm::lookAt(v.eye, center, glm::vec3(0, 0, 1));
  v.projection = glm::perspective(fov, float(width) / float(height), 0.05f * distance, 3.f * distance);
  return v;
}

MeshRenderer::MeshRenderer(const Mesh& mesh) : gl_(std::make_unique<Gl>()) {
  Gl& g = *gl_;
  g.program = link_program({"mesh.vert", "mesh.frag"});
  g.vao = GlVertexArray::create();
  auto upload = [](GlBuffer& b, const void* data, std::size_t bytes) {
    b = GlBuffer::create();
    glNamedBufferStorage(b.get(), GLsizeiptr(std::max<std::size_t>(bytes, 4)), bytes ? data : nullptr, 0);
  };
  upload(g.positions, mesh.positions.data(), mesh.positions.size() * sizeof(glm::vec3));
  upload(g.normals, mesh.normals.data(), mesh.normals.size() * sizeof(glm::vec3));
  upload(g.rings, mesh.ring_of_vertex.data(), mesh.ring_of_vertex.size() * 4);
  upload(g.indices, mesh.indices.data(), mesh.indices.size() * 4);
  std::vector<glm::vec4> packed(3 * mesh.ring_count());  // see mesh.vert
  for (std::size_t r = 0; r < mesh.ring_count(); ++r) {
    packed[3 * r] = glm::vec4(mesh.ring_center[r], mesh.ring_radius[r]);
    packed[3 * r + 1] = glm::vec4(mesh.ring_normal[r], mesh.ring_value[r]);
    packed[3 * r + 2] = glm::vec4(mesh.ring_binormal[r], mesh.ring_opacity[r]);
  }
  upload(g.ring_data, packed.data(), packed.size() * sizeof(glm::vec4));
  glVertexArrayVertexBuffer(g.vao.get(), 0, g.positions.get(), 0, sizeof(glm::vec3));
  glVertexArrayVertexBuffer(g.vao.get(), 1, g.normals.get(), 0, sizeof(glm::vec3));
  glVertexArrayVertexBuffer(g.vao.get(), 2, g.rings.get(), 0, 4);
  glVertexArrayAttribFormat(g.vao.get(), 0, 3, GL_FLOAT, GL_FALSE, 0);
  glVertexArrayAttribFormat(g.vao.get(), 1, 3, GL_FLOAT, GL_FALSE, 0);
  glVertexArrayAttribIFormat(g.vao.get(), 2, 1, GL_UNSIGNED_INT, 0);
  for (GLuint a = 0; a < 3; ++a) {
    glVertexArrayAttribBinding(g.vao.get(), a, a);
    glEnableVertexArrayAttrib(g.vao.get(), a);
  }
  glVertexArrayElementBuffer(g.vao.get(), g.indices.get());
  indices_ = mesh.indices.size();
}

MeshRenderer::~MeshRenderer() = default;

void MeshRenderer::set_distance_table(const DistanceTable& t) {
  if (t.size < 2 || t.layers < 1 || t.distances.size() != std::size_t(t.layers) * std::size_t(t.size) * std::size_t(t.size)) {
    throw std::invalid_argument("distance table is empty or inconsistent");
  }
  Gl& g = *gl_;
  g.distance = GlTexture::create_texture(GL_TEXTURE_3D);
  glTextureStorage3D(g.distance.get(), 1, GL_R32F, t.size, t.size, t.layers);
  glTextureSubImage3D(g.distance.get(), 0, 0, 0, 0, t.size, t.size, t.layers, GL_RED, GL_FLOAT, t.distances.data());
  glTextureParameteri(g.distance.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(g.distance.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(g.distance.get(), GL_TEXTURE_WRAP_S, GL_REPEAT);  // angles are periodic
  glTextureParameteri(g.distance.get(), GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTextureParameteri(g.distance.get(), GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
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
  g.layer_of_value = GlTexture::create_texture(GL_TEXTURE_1D);
  glTextureStorage1D(g.layer_of_value.get(), 1, GL_R32F, n);
  glTextureSubImage1D(g.layer_of_value.get(), 0, 0, n, GL_RED, GL_FLOAT, layer.data());
  glTextureParameteri(g.layer_of_value.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(g.layer_of_value.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(g.layer_of_value.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  g.table_radius = t.radius;
}

Image MeshRenderer::render(const View& v) {
  draw(v);
  return capture();
}

void MeshRenderer::draw(const View& v) {
  if (v.width < 1 || v.height < 1 || v.width > 16384 || v.height > 16384) {
    throw std::invalid_argument("render size " + std::to_string(v.width) + "x" + std::to_string(v.height) + " is not in 1..16384");
  }
  Gl& g = *gl_;
  if (g.width != v.width || g.height != v.height) {
    g.color = GlTexture::create_texture(GL_TEXTURE_2D);
    glTextureStorage2D(g.color.get(), 1, GL_RGBA32F, v.width, v.height);
    g.normal = GlTexture::create_texture(GL_TEXTURE_2D);
    glTextureStorage2D(g.normal.get(), 1, GL_RGBA16F, v.width, v.height);
    g.depth = GlTexture::create_texture(GL_TEXTURE_2D);  // a texture: the outline pass reads it
    glTextureStorage2D(g.depth.get(), 1, GL_DEPTH_COMPONENT32F, v.width, v.height);
    g.fbo = GlFramebuffer::create();
    glNamedFramebufferTexture(g.fbo.get(), GL_COLOR_ATTACHMENT0, g.color.get(), 0);
    glNamedFramebufferTexture(g.fbo.get(), GL_COLOR_ATTACHMENT1, g.normal.get(), 0);
    glNamedFramebufferTexture(g.fbo.get(), GL_DEPTH_ATTACHMENT, g.depth.get(), 0);
    if (glCheckNamedFramebufferStatus(g.fbo.get(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("offscreen framebuffer is incomplete");
    }
    auto target = [&](GlTexture& t, GLenum format) {
      t = GlTexture::create_texture(GL_TEXTURE_2D);
      glTextureStorage2D(t.get(), 1, format, v.width, v.height);
    };
    target(g.b0, GL_R32F);
    target(g.b, GL_RGBA32F);
    target(g.accum, GL_RGBA32F);
    g.moment_fbo = GlFramebuffer::create();
    glNamedFramebufferTexture(g.moment_fbo.get(), GL_COLOR_ATTACHMENT0, g.b0.get(), 0);
    glNamedFramebufferTexture(g.moment_fbo.get(), GL_COLOR_ATTACHMENT1, g.b.get(), 0);
    const GLenum both[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    glNamedFramebufferDrawBuffers(g.moment_fbo.get(), 2, both);
    g.accum_fbo = GlFramebuffer::create();
    glNamedFramebufferTexture(g.accum_fbo.get(), GL_COLOR_ATTACHMENT0, g.accum.get(), 0);
    target(g.peel_color, GL_RGBA32F);
    for (GlTexture& d : g.peel_depth) target(d, GL_DEPTH_COMPONENT32F);
    g.peel_fbo = GlFramebuffer::create();
    glNamedFramebufferTexture(g.peel_fbo.get(), GL_COLOR_ATTACHMENT0, g.peel_color.get(), 0);
    g.width = v.width;
    g.height = v.height;
  }
  if (g.transfer_name != v.colormap) {
    const std::vector<glm::vec3> table = colormap_table(v.colormap);
    g.transfer = GlTexture::create_texture(GL_TEXTURE_1D);
    glTextureStorage1D(g.transfer.get(), 1, GL_RGB32F, GLsizei(table.size()));
    glTextureSubImage1D(g.transfer.get(), 0, 0, GLsizei(table.size()), GL_RGB, GL_FLOAT, table.data());
    glTextureParameteri(g.transfer.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(g.transfer.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(g.transfer.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    g.transfer_name = v.colormap;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, g.fbo.get());
  glViewport(0, 0, v.width, v.height);
  const GLenum color_and_normal[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glNamedFramebufferDrawBuffers(g.fbo.get(), 2, color_and_normal);
  const float no_normal[4] = {0, 0, 0, 0};
  glClearNamedFramebufferfv(g.fbo.get(), GL_COLOR, 1, no_normal);
  glClearNamedFramebufferfv(g.fbo.get(), GL_COLOR, 0, &v.background.x);
  const float one = 1.f;
  glClearNamedFramebufferfv(g.fbo.get(), GL_DEPTH, 0, &one);
  const bool transparent = v.transparency != View::Transparency::Opaque;
  const std::vector<float> opacity = v.opacity_map.size() >= 2 ? v.opacity_map : std::vector<float>{1.f, 1.f};
  if (!g.opacity_map || g.opacity_values != opacity) {
    g.opacity_map = GlTexture::create_texture(GL_TEXTURE_1D);
    glTextureStorage1D(g.opacity_map.get(), 1, GL_R32F, GLsizei(opacity.size()));
    glTextureSubImage1D(g.opacity_map.get(), 0, 0, GLsizei(opacity.size()), GL_RED, GL_FLOAT, opacity.data());
    glTextureParameteri(g.opacity_map.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(g.opacity_map.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(g.opacity_map.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    g.opacity_values = opacity;
  }
  if (transparent && v.sigma > 0.f && !g.distance) {
    throw std::invalid_argument("volumetric opacity needs a distance table (set_distance_table)");
  }
  const glm::vec3 view_dir = -glm::vec3(v.view[0][2], v.view[1][2], v.view[2][2]);
  const bool orthographic = v.projection[3][3] == 1.f;
  // Uniforms and buffers every mesh program reads, then the draw.
  auto draw_mesh = [&](GLuint prog) {
    glUseProgram(prog);
    const glm::mat4 vp = v.projection * v.view;
    glUniformMatrix4fv(glGetUniformLocation(prog, "u_view_projection"), 1, GL_FALSE, glm::value_ptr(vp));
    glUniform3fv(glGetUniformLocation(prog, "u_eye"), 1, glm::value_ptr(v.eye));
    glUniform3fv(glGetUniformLocation(prog, "u_view_dir"), 1, glm::value_ptr(view_dir));
    glUniform1i(glGetUniformLocation(prog, "u_orthographic"), orthographic);
    glUniform1f(glGetUniformLocation(prog, "u_roughness"), v.roughness);
    glUniform1f(glGetUniformLocation(prog, "u_sigma"), v.sigma);
    glUniform1f(glGetUniformLocation(prog, "u_alpha"), v.alpha);
    glUniform1f(glGetUniformLocation(prog, "u_table_radius"), g.table_radius);
    glBindTextureUnit(0, g.transfer.get());
    glUniform1i(glGetUniformLocation(prog, "u_transfer"), 0);
    if (g.distance) {
      glBindTextureUnit(1, g.distance.get());
      glBindTextureUnit(2, g.layer_of_value.get());
    }
    glUniform1i(glGetUniformLocation(prog, "u_distance"), 1);
    glUniform1i(glGetUniformLocation(prog, "u_layer_of_value"), 2);
    glBindTextureUnit(10, g.opacity_map.get());
    glUniform1i(glGetUniformLocation(prog, "u_opacity_map"), 10);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, g.ring_data.get());
    glBindVertexArray(g.vao.get());
    glDrawElements(GL_TRIANGLES, GLsizei(indices_), GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
  };
  if (indices_ && !transparent) {
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    draw_mesh(g.program.get());
    if (v.outlines) {
      if (!g.outline) {
        g.outline = link_program({"fullscreen.vert", "outline.frag"});
        if (!g.empty_vao) g.empty_vao = GlVertexArray::create();
      }
      glNamedFramebufferDrawBuffer(g.fbo.get(), GL_COLOR_ATTACHMENT0);
      glDisable(GL_DEPTH_TEST);
      glEnable(GL_BLEND);
      glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      glDepthMask(GL_FALSE);
      glUseProgram(g.outline.get());
      glBindTextureUnit(6, g.depth.get());
      glBindTextureUnit(7, g.normal.get());
      const GLuint o = g.outline.get();
      glUniform1i(glGetUniformLocation(o, "u_depth"), 6);
      glUniform1i(glGetUniformLocation(o, "u_normal"), 7);
      const glm::mat4 inverse_projection = glm::inverse(v.projection);
      glUniformMatrix4fv(glGetUniformLocation(o, "u_inverse_projection"), 1, GL_FALSE, glm::value_ptr(inverse_projection));
      glUniform1f(glGetUniformLocation(o, "u_width"), v.outline_width);
      glUniform1f(glGetUniformLocation(o, "u_depth_jump"), v.outline_depth_jump);
      glUniform1f(glGetUniformLocation(o, "u_crease_cos"), std::cos(glm::radians(v.crease_degrees)));
      glUniform4fv(glGetUniformLocation(o, "u_outline_color"), 1, &v.outline_color.x);
      glBindVertexArray(g.empty_vao.get());
      glDrawArrays(GL_TRIANGLES, 0, 3);
      glBindVertexArray(0);
      glDisable(GL_BLEND);
      glDepthMask(GL_TRUE);
    }
  } else if (indices_) {
    glNamedFramebufferDrawBuffer(g.fbo.get(), GL_COLOR_ATTACHMENT0);
    // Each view ray meets a tube's front surface once: that fragment carries the whole chord.
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glEnable(GL_BLEND);
    if (v.transparency == View::Transparency::Exact) {
      if (!g.peel) {
        g.peel = link_program({"mesh.vert", "peel.frag"});
        g.copy = link_program({"fullscreen.vert", "copy_texture.frag"});
        if (!g.empty_vao) g.empty_vao = GlVertexArray::create();
      }
      // Front to back: accumulate each peeled layer "under" what is in front of it.
      const float zero[4] = {0, 0, 0, 0};
      glClearNamedFramebufferfv(g.accum_fbo.get(), GL_COLOR, 0, zero);
      const float no_depth = 0.f, far_depth = 1.f;
      glClearTexImage(g.peel_depth[1].get(), 0, GL_DEPTH_COMPONENT, GL_FLOAT, &no_depth);
      GLuint query = 0;
      glGenQueries(1, &query);
      for (int layer = 0; layer < 256; ++layer) {
        const GlTexture& previous = g.peel_depth[(layer + 1) % 2];
        const GlTexture& current = g.peel_depth[layer % 2];
        glNamedFramebufferTexture(g.peel_fbo.get(), GL_DEPTH_ATTACHMENT, current.get(), 0);
        glBindFramebuffer(GL_FRAMEBUFFER, g.peel_fbo.get());
        glClearNamedFramebufferfv(g.peel_fbo.get(), GL_COLOR, 0, zero);
        glClearNamedFramebufferfv(g.peel_fbo.get(), GL_DEPTH, 0, &far_depth);
        glDisable(GL_BLEND);
        glEnable(GL_DEPTH_TEST);
        glDepthMask(GL_TRUE);
        glDepthFunc(GL_LESS);
        glUseProgram(g.peel.get());
        glBindTextureUnit(8, previous.get());
        glUniform1i(glGetUniformLocation(g.peel.get(), "u_previous_depth"), 8);
        glBeginQuery(GL_ANY_SAMPLES_PASSED, query);
        draw_mesh(g.peel.get());
        glEndQuery(GL_ANY_SAMPLES_PASSED);
        GLuint any = 0;
        glGetQueryObjectuiv(query, GL_QUERY_RESULT, &any);
        if (!any) break;
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_CULL_FACE);
        glEnable(GL_BLEND);
        glBlendFuncSeparate(GL_ONE_MINUS_DST_ALPHA, GL_ONE, GL_ONE_MINUS_DST_ALPHA, GL_ONE);  // "under"
        glBindFramebuffer(GL_FRAMEBUFFER, g.accum_fbo.get());
        glUseProgram(g.copy.get());
        glBindTextureUnit(9, g.peel_color.get());
        glUniform1i(glGetUniformLocation(g.copy.get(), "u_source"), 9);
        glBindVertexArray(g.empty_vao.get());
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glBindVertexArray(0);
        glEnable(GL_CULL_FACE);
      }
      glDeleteQueries(1, &query);
      // The accumulated layers over the background-cleared target.
      glBindFramebuffer(GL_FRAMEBUFFER, g.fbo.get());
      glNamedFramebufferDrawBuffer(g.fbo.get(), GL_COLOR_ATTACHMENT0);
      glDisable(GL_DEPTH_TEST);
      glDisable(GL_CULL_FACE);
      glEnable(GL_BLEND);
      glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied over
      glUseProgram(g.copy.get());
      glBindTextureUnit(9, g.accum.get());
      glUniform1i(glGetUniformLocation(g.copy.get(), "u_source"), 9);
      glBindVertexArray(g.empty_vao.get());
      glDrawArrays(GL_TRIANGLES, 0, 3);
      glBindVertexArray(0);
    } else if (v.transparency == View::Transparency::Blended) {
      if (!g.volumetric) g.volumetric = link_program({"mesh.vert", "mesh_volumetric.frag"});
      glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied over
      draw_mesh(g.volumetric.get());
    } else {
      if (!g.moments) {
        g.moments = link_program({"mesh.vert", "mboit_moments.frag"});
        g.resolve = link_program({"mesh.vert", "mboit_resolve.frag"});
        g.composite = link_program({"fullscreen.vert", "mboit_composite.frag"});
        g.empty_vao = GlVertexArray::create();
      }
      const float zero[4] = {0, 0, 0, 0};
      glBlendFunc(GL_ONE, GL_ONE);  // additive
      glBindFramebuffer(GL_FRAMEBUFFER, g.moment_fbo.get());
      glClearNamedFramebufferfv(g.moment_fbo.get(), GL_COLOR, 0, zero);
      glClearNamedFramebufferfv(g.moment_fbo.get(), GL_COLOR, 1, zero);
      draw_mesh(g.moments.get());
      glBindFramebuffer(GL_FRAMEBUFFER, g.accum_fbo.get());
      glClearNamedFramebufferfv(g.accum_fbo.get(), GL_COLOR, 0, zero);
      glUseProgram(g.resolve.get());
      glBindTextureUnit(3, g.b0.get());
      glBindTextureUnit(4, g.b.get());
      glUniform1i(glGetUniformLocation(g.resolve.get(), "u_b0"), 3);
      glUniform1i(glGetUniformLocation(g.resolve.get(), "u_b"), 4);
      draw_mesh(g.resolve.get());
      // Composite replaces the (background-cleared) colour target.
      glDisable(GL_BLEND);
      glDisable(GL_CULL_FACE);
      glBindFramebuffer(GL_FRAMEBUFFER, g.fbo.get());
      glNamedFramebufferDrawBuffer(g.fbo.get(), GL_COLOR_ATTACHMENT0);
      glUseProgram(g.composite.get());
      glBindTextureUnit(3, g.b0.get());
      glBindTextureUnit(5, g.accum.get());
      glUniform1i(glGetUniformLocation(g.composite.get(), "u_b0"), 3);
      glUniform1i(glGetUniformLocation(g.composite.get(), "u_accum"), 5);
      glUniform4fv(glGetUniformLocation(g.composite.get(), "u_background"), 1, &v.background.x);
      glBindVertexArray(g.empty_vao.get());
      glDrawArrays(GL_TRIANGLES, 0, 3);
      glBindVertexArray(0);
    }
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glEnable(GL_DEPTH_TEST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (const GLenum e = glGetError(); e != GL_NO_ERROR) throw std::runtime_error("OpenGL error " + std::to_string(e) + " while rendering");
}

Image MeshRenderer::capture() const {
  const Gl& g = *gl_;
  Image img;
  img.width = g.width;
  img.height = g.height;
  img.pixels.resize(std::size_t(g.width) * std::size_t(g.height));
  std::vector<glm::vec4> rows(img.pixels.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTextureImage(g.color.get(), 0, GL_RGBA, GL_FLOAT, GLsizei(rows.size() * sizeof(glm::vec4)), rows.data());
  for (int y = 0; y < g.height; ++y) {  // GL rows start at the bottom
    std::copy_n(rows.begin() + std::ptrdiff_t(y) * g.width, g.width, img.pixels.begin() + std::ptrdiff_t(g.height - 1 - y) * g.width);
  }
  return img;
}

void MeshRenderer::blit_to(unsigned framebuffer, int width, int height) const {
  const Gl& g = *gl_;
  glBlitNamedFramebuffer(g.fbo.get(), framebuffer, 0, 0, g.width, g.height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_LINEAR);
}

}  // namespace fc

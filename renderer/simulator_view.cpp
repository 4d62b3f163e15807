#include "renderer/simulator_view.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "renderer/display_frame.h"
#include "renderer/gl/gl_object.h"
#include "renderer/gl/program.h"
#include "renderer/texture_units.h"

namespace fc {

namespace {
struct Vertex {
  glm::vec3 position;
  glm::vec2 uv;
};

struct ChannelImage {
  int window = 0, channel = 0, screen = 0;
  EyeView view;
  GlTexture texture;
};
}  // namespace

struct SimulatorView::Gl {
  Display scaled;  // the channels at the simulator's resolution
  GlProgram program;
  GlVertexArray vao;
  GlBuffer vertices;
  std::size_t capacity = 0;
  std::vector<ChannelImage> channels;
  GlFramebuffer fbo;  // render(): offscreen colour + depth
  GlTexture color, depth;
  int width = 0, height = 0;
};

SimulatorView::SimulatorView(const Display& display, float channel_scale) : display_(display), gl_(std::make_unique<Gl>()) {
  Gl& g = *gl_;
  g.scaled = scaled_display(display, channel_scale);
  g.program = link_program({"simulator.vert", "simulator.frag"});
  g.vao = GlVertexArray::create();
  for (std::size_t w = 0; w < g.scaled.windows.size(); ++w) {
    const Window& win = g.scaled.windows[w];
    std::vector<bool> seen(win.channels.size(), false);
    for (const EyeView& v : eye_views(win, g.scaled.stereo)) {
      if (seen[std::size_t(v.channel)]) continue;  // one image per channel: its left (or only) eye
      seen[std::size_t(v.channel)] = true;
      ChannelImage c;
      c.window = int(w);
      c.channel = v.channel;
      c.screen = win.channels[std::size_t(v.channel)].screen;
      c.view = v;
      c.texture = GlTexture::create_texture(GL_TEXTURE_2D);
      glTextureStorage2D(c.texture.get(), 1, GL_RGBA32F, v.viewport[2], v.viewport[3]);
      glTextureParameteri(c.texture.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTextureParameteri(c.texture.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      g.channels.push_back(std::move(c));
    }
  }
}

SimulatorView::~SimulatorView() = default;

void SimulatorView::set_eye_separation(float metres) { gl_->scaled.stereo.eye_separation = metres; }

SimulatorView::Outside SimulatorView::outside_view(const FrameState& f, const SimulatorCamera& camera, int width, int height) const {
  // The outside view in the left three quarters, orbiting the room's centre.
  Bounds room;
  for (const Screen& s : gl_->scaled.screens)
    for (const glm::vec3& p : {s.bottom_left, s.bottom_right, s.top_left, s.top_right()}) room.add(p);
  room.add(f.head_position);
  const float radius = std::max(room.radius(), 0.1f);
  const float distance = camera.distance > 0.f ? camera.distance : 2.4f * radius;
  const glm::vec3 eye = room.center() + distance * glm::vec3(std::cos(camera.pitch) * std::sin(camera.yaw), std::sin(camera.pitch),
                                                                std::cos(camera.pitch) * std::cos(camera.yaw));
  Outside o;
  o.outside_width = std::max(1, width * 3 / 4);
  o.clip_from_room = glm::perspective(glm::radians(50.f), float(o.outside_width) / float(std::max(height, 1)), 0.02f * distance, 10.f * distance) *
                     glm::lookAt(eye, room.center(), glm::vec3(0, 1, 0));
  return o;
}

void SimulatorView::draw(Renderer& renderer, const FrameState& f, const Bounds& world_bounds, const View& style, const SimulatorCamera& camera,
                         unsigned framebuffer, int width, int height) {
  Gl& g = *gl_;
  const HeadPose head{f.head_position, f.head_orientation};
  // Every channel as the display shows it, from the simulated head.
  for (ChannelImage& c : g.channels) {
    renderer.draw(eye_view(g.scaled, g.scaled.windows[std::size_t(c.window)], c.view, head, f.room_from_world, world_bounds, style));
    renderer.copy_color_to(c.texture.get());
  }
  // Geometry: screen quads, then lines (screen edges, the head marker, its view direction).
  std::vector<Vertex> v;
  for (const ChannelImage& c : g.channels) {
    const Screen& s = g.scaled.screens[std::size_t(c.screen)];
    for (const Vertex& q : {Vertex{s.bottom_left, {0, 0}}, Vertex{s.bottom_right, {1, 0}}, Vertex{s.top_right(), {1, 1}},
                            Vertex{s.bottom_left, {0, 0}}, Vertex{s.top_right(), {1, 1}}, Vertex{s.top_left, {0, 1}}})
      v.push_back(q);
  }
  const std::size_t quads = v.size();
  for (const Screen& s : g.scaled.screens) {
    const glm::vec3 corners[] = {s.bottom_left, s.bottom_right, s.top_right(), s.top_left};
    for (int k = 0; k < 4; ++k) v.push_back({corners[k], {}}), v.push_back({corners[(k + 1) % 4], {}});
  }
  const std::size_t screen_lines = v.size() - quads;
  const glm::vec3 right = f.head_orientation * glm::vec3(0.08f, 0, 0), up = f.head_orientation * glm::vec3(0, 0.08f, 0),
                  back = f.head_orientation * glm::vec3(0, 0, 0.08f);
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {  // the head as a cube of 16 cm
      const float sa = a ? 1.f : -1.f, sb = b ? 1.f : -1.f;
      const glm::vec3 p = f.head_position;
      v.push_back({p - right + sa * up + sb * back, {}}), v.push_back({p + right + sa * up + sb * back, {}});
      v.push_back({p + sa * right - up + sb * back, {}}), v.push_back({p + sa * right + up + sb * back, {}});
      v.push_back({p + sa * right + sb * up - back, {}}), v.push_back({p + sa * right + sb * up + back, {}});
    }
  v.push_back({f.head_position, {}});
  v.push_back({f.head_position - 6.f * back, {}});  // where the head looks
  const std::size_t head_lines = v.size() - quads - screen_lines;
  if (v.size() > g.capacity) {
    g.capacity = v.size() * 2;
    g.vertices = GlBuffer::create();
    glNamedBufferStorage(g.vertices.get(), GLsizeiptr(g.capacity * sizeof(Vertex)), nullptr, GL_DYNAMIC_STORAGE_BIT);
    glVertexArrayVertexBuffer(g.vao.get(), 0, g.vertices.get(), 0, sizeof(Vertex));
    glVertexArrayAttribFormat(g.vao.get(), 0, 3, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribFormat(g.vao.get(), 1, 2, GL_FLOAT, GL_FALSE, offsetof(Vertex, uv));
    for (GLuint a = 0; a < 2; ++a) {
      glVertexArrayAttribBinding(g.vao.get(), a, 0);
      glEnableVertexArrayAttrib(g.vao.get(), a);
    }
  }
  glNamedBufferSubData(g.vertices.get(), 0, GLsizeiptr(v.size() * sizeof(Vertex)), v.data());

  const Outside outside = outside_view(f, camera, width, height);
  const int outside_w = outside.outside_width;
  const glm::mat4& vp = outside.clip_from_room;
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  if (framebuffer == 0) glDrawBuffer(GL_BACK);
  glViewport(0, 0, width, height);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glClearColor(0.12f, 0.12f, 0.14f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const GLuint prog = g.program.get();
  glUseProgram(prog);
  glUniform1i(glGetUniformLocation(prog, "u_image"), unit::kChannelImage);
  glBindVertexArray(g.vao.get());
  glViewport(0, 0, outside_w, height);
  glUniformMatrix4fv(glGetUniformLocation(prog, "u_view_projection"), 1, GL_FALSE, glm::value_ptr(vp));
  glUniform1i(glGetUniformLocation(prog, "u_textured"), 1);
  for (std::size_t i = 0; i < g.channels.size(); ++i) {
    glBindTextureUnit(unit::kChannelImage, g.channels[i].texture.get());
    glDrawArrays(GL_TRIANGLES, GLint(6 * i), 6);
  }
  glUniform1i(glGetUniformLocation(prog, "u_textured"), 0);
  glUniform4f(glGetUniformLocation(prog, "u_color"), 0.85f, 0.85f, 0.9f, 1.f);
  glDrawArrays(GL_LINES, GLint(quads), GLsizei(screen_lines));
  glUniform4f(glGetUniformLocation(prog, "u_color"), 1.f, 0.8f, 0.1f, 1.f);
  glDisable(GL_DEPTH_TEST);  // the head shows through the walls
  glDrawArrays(GL_LINES, GLint(quads + screen_lines), GLsizei(head_lines));
  // The grid: every channel's image in the right quarter, top to bottom.
  const int grid_x = outside_w, grid_w = width - outside_w;
  const int n = int(g.channels.size());
  const int cols = n > 4 ? 2 : 1, rows = (n + cols - 1) / cols;
  const int cell_w = grid_w / cols, cell_h = height / std::max(rows, 1);
  const glm::mat4 unit = glm::ortho(0.f, 1.f, 0.f, 1.f, -1.f, 1.f);
  glUniformMatrix4fv(glGetUniformLocation(prog, "u_view_projection"), 1, GL_FALSE, glm::value_ptr(unit));
  glUniform1i(glGetUniformLocation(prog, "u_textured"), 1);
  std::vector<Vertex> cell{{{0, 0, 0}, {0, 0}}, {{1, 0, 0}, {1, 0}}, {{1, 1, 0}, {1, 1}}, {{0, 0, 0}, {0, 0}}, {{1, 1, 0}, {1, 1}}, {{0, 1, 0}, {0, 1}}};
  glNamedBufferSubData(g.vertices.get(), 0, GLsizeiptr(cell.size() * sizeof(Vertex)), cell.data());
  for (int i = 0; i < n && cell_w > 2 && cell_h > 2; ++i) {
    const glm::ivec4 vpx = g.channels[std::size_t(i)].view.viewport;
    const float aspect = float(vpx[2]) / float(vpx[3]);
    int w = cell_w - 4, h = int(float(w) / aspect);
    if (h > cell_h - 4) h = cell_h - 4, w = int(float(h) * aspect);
    const int x = grid_x + (i % cols) * cell_w + (cell_w - w) / 2, y = height - (i / cols + 1) * cell_h + (cell_h - h) / 2;
    glViewport(x, y, std::max(w, 1), std::max(h, 1));
    glBindTextureUnit(unit::kChannelImage, g.channels[std::size_t(i)].texture.get());
    glDrawArrays(GL_TRIANGLES, 0, 6);
  }
  glBindVertexArray(0);
  glEnable(GL_DEPTH_TEST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

Image SimulatorView::render(Renderer& renderer, const FrameState& f, const Bounds& world_bounds, const View& style, const SimulatorCamera& camera,
                            int width, int height) {
  Gl& g = *gl_;
  if (g.width != width || g.height != height) {
    g.color = GlTexture::create_texture(GL_TEXTURE_2D);
    glTextureStorage2D(g.color.get(), 1, GL_RGBA32F, width, height);
    g.depth = GlTexture::create_texture(GL_TEXTURE_2D);
    glTextureStorage2D(g.depth.get(), 1, GL_DEPTH_COMPONENT32F, width, height);
    g.fbo = GlFramebuffer::create();
    glNamedFramebufferTexture(g.fbo.get(), GL_COLOR_ATTACHMENT0, g.color.get(), 0);
    glNamedFramebufferTexture(g.fbo.get(), GL_DEPTH_ATTACHMENT, g.depth.get(), 0);
    g.width = width;
    g.height = height;
  }
  draw(renderer, f, world_bounds, style, camera, g.fbo.get(), width, height);
  Image img;
  img.width = width;
  img.height = height;
  std::vector<glm::vec4> rows(std::size_t(width) * std::size_t(height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTextureImage(g.color.get(), 0, GL_RGBA, GL_FLOAT, GLsizei(rows.size() * sizeof(glm::vec4)), rows.data());
  img.pixels.resize(rows.size());
  for (int y = 0; y < height; ++y)
    std::copy_n(rows.begin() + std::ptrdiff_t(y) * width, width, img.pixels.begin() + std::ptrdiff_t(height - 1 - y) * width);
  return img;
}

}  // namespace fc

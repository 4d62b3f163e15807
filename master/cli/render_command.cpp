// flowcave render: the scene rendered in a window where there is a display (orbiting; Escape or
// closing the window ends it), else headless with EGL; frames are written as PNG and OpenEXR.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "master/cli/commands.h"
#include "master/cli/scene_source.h"
#include "master/io/file_bytes.h"
#include "master/io/input_error.h"
#include "master/cli/edit_options.h"
#include "master/session/session.h"
#include "master/transport/frame_transport.h"

#include <nlohmann/json.hpp>
#include "renderer/gl/headless_context.h"
#include "renderer/gl/window_context.h"
#include "renderer/renderer.h"

namespace fc {

namespace {
struct RenderCommand {
  SceneSource source;
  std::string out = "out";
  int width = 1280, height = 720;
  int frames = -1;  // window: until closed; headless: one
  std::string window = "auto";
  int device = -1;
  bool depth = false;
  EditOptions edit;
};

// The framing view turned by `angle` about the vertical axis through the scene's centre.
View orbit(const View& base, const glm::vec3& center, float angle) {
  View v = base;
  const glm::mat4 turn = glm::rotate(glm::mat4(1.f), angle, glm::vec3(0, 0, 1));
  v.eye = center + glm::vec3(turn * glm::vec4(base.eye - center, 0.f));
  v.view = glm::lookAt(v.eye, center, glm::vec3(0, 0, 1));
  return v;
}

void write_frame(const Image& image, const std::filesystem::path& dir, int index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04d", index);
  write_png(dir / (std::string(name) + ".png"), image);
  write_exr(dir / (std::string(name) + ".exr"), image);  // with a Z channel when captured with depth
}
}  // namespace

CommandRun add_render_command(CLI::App& app) {
  auto cmd = std::make_shared<RenderCommand>();
  CLI::App* sub = app.add_subcommand("render", "Render the scene in a window, or headless (EGL) to PNG and OpenEXR images");
  add_scene_source_options(*sub, cmd->source);
  sub->add_option("--out", cmd->out, "output folder for frame_NNNN.png and .exr")->capture_default_str();
  sub->add_option("--width", cmd->width, "image width")->capture_default_str()->check(CLI::Range(1, 16384));
  sub->add_option("--height", cmd->height, "image height")->capture_default_str()->check(CLI::Range(1, 16384));
  sub->add_option("--frames", cmd->frames,
                 "headless: frames written, one orbit in all (default 1); window: frames shown (default: until closed)")
      ->check(CLI::Range(1, 100000));
  sub->add_option("--window", cmd->window, "auto (a window where there is a display), yes, or no (headless)")
      ->capture_default_str()->check(CLI::IsMember({"auto", "yes", "no"}));
  sub->add_flag("--depth", cmd->depth, "write a float Z channel (distance from the eye) into the EXR images");
  sub->add_option("--device", cmd->device, "EGL device index for headless rendering (-1: the first that works)")->capture_default_str();
  add_edit_options(*sub, cmd->edit);
  return [cmd, sub]() -> int {
    if (!sub->parsed()) return -1;
    RenderCommand& c = *cmd;
    std::unique_ptr<GlfwSession> glfw;
    std::unique_ptr<WindowContext> window;
    std::unique_ptr<HeadlessContext> headless;
    if (c.window != "no") {
      std::string why;
      glfw = GlfwSession::start(&why);
      WindowOptions options;
      options.size = {c.width, c.height};
      if (glfw) window = WindowContext::create(*glfw, options, &why);
      if (!window && c.window == "yes") throw std::runtime_error("cannot open a window: " + why);
      if (!window) std::fprintf(stderr, "flowcave: %s; rendering headless with EGL\n", why.c_str());
    }
    // The session: the scene, its clock and its edits (the camera is this command's own orbit).
    SessionOptions o = session_options_of(c.source);
    o.windows = window != nullptr;
    const int n = window ? c.frames : std::max(c.frames, 1);
    if (n > 0) o.frames = n;
    // Headless: one pulse cycle per orbit of n frames at 1/60 s; in a window, every 4 seconds.
    o.period = window ? 4.0 : double(n) / 60.0;
    apply_edit_options(c.edit, o);
    LocalTransport transport;
    Session session(std::move(o), transport);
    if (!window) headless = HeadlessContext::create(c.device);
    const GlContext& context = window ? static_cast<const GlContext&>(*window) : *headless;
    std::fprintf(stderr, "flowcave: rendering %s on %s (%s)\n", window ? "in a window" : "headless", context.info().renderer.c_str(),
                 context.info().version.c_str());
    // Framed once, by the first scene: edits do not move the camera.
    const Bounds bounds = session.bounds();
    const View framed = framing_view(bounds, c.width, c.height);
    const glm::vec3 center = bounds.empty ? glm::vec3(0.5f) : bounds.center();
    const std::size_t triangles = triangle_count(*session.scene());
    report_color_range(*session.scene(), session.spec());
    Renderer renderer;
    std::filesystem::create_directories(c.out);
    const auto t0 = std::chrono::steady_clock::now();
    int shown = 0;
    for (;; ++shown) {
      SessionInput in;
      in.close = window && window->should_close();
      const SessionFrame f = session.next_frame(in);
      if (f.stop) break;
      renderer.set_scene(f.scene);
      renderer.set_style(*f.style);
      View base(f.style->view);
      base.width = framed.width, base.height = framed.height;
      base.eye = framed.eye, base.view = framed.view, base.projection = framed.projection;
      View v = orbit(base, center, window ? 0.004f * float(shown) : 2.f * std::numbers::pi_v<float> * float(shown) / float(n));
      v.phase = f.state.phase;
      if (window) {
        int w = 0, h = 0;
        window->framebuffer_size(w, h);
        if (w > 0 && h > 0) {
          v.width = w;
          v.height = h;
          v.projection = glm::perspective(glm::radians(40.f), float(w) / float(h), 0.01f, 100.f);
          renderer.draw(v);
          renderer.blit_to(0, w, h);
        }
        window->swap_buffers();
        glfw->poll_events();
      } else {
        write_frame(renderer.render(v, c.depth), c.out, shown);
      }
      session.swapped();
    }
    if (window) write_frame(renderer.capture(c.depth), c.out, 0);  // the last frame shown
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::printf("rendered %zu triangles, %d frame%s at %dx%d %s in %.1f ms; wrote %s/frame_0000.png%s\n", triangles, shown,
                shown == 1 ? "" : "s", c.width, c.height, window ? "in a window" : "headless", ms, c.out.c_str(),
                shown > 1 && !window ? " ..." : "");
    return 0;
  };
}

}  // namespace fc

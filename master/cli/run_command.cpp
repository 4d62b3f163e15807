// flowcave run: the scene on a display (desktop, CAVE, wall): one render thread per window,
// all swapping together. In windows where there is a display, else headless with EGL, writing
// every window's image per frame (and with --channels every eye view's).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <numbers>
#include <type_traits>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "master/cli/commands.h"
#include "master/cli/scene_source.h"
#include "master/cli/size_option.h"
#include "master/cli/edit_options.h"
#include "master/cli/console_driver.h"
#include "master/session/session.h"
#include "core/serialize.h"
#include "master/transport/frame_transport.h"
#include "renderer/renderer.h"
#include "master/transport/mpi_session.h"
#include "renderer/channel_frustum.h"
#include "renderer/display_threads.h"
#include "renderer/gl/headless_context.h"
#include "renderer/gui_pass.h"
#include "renderer/simulator_view.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace fc {

namespace {
struct RunCommand {
  std::string display;
  SceneSource source;
  std::string out = "out";
  int frames = -1;  // window: until closed; headless: one
  std::string window = "auto";
  int node = -1;    // -1: every window
  bool channels = false;
  double timestep = 0.0;  // 0: real time in windows, 1/60 s headless
  double period = 10.0;  // seconds per animation cycle and per turn of the default navigation
  std::string swap_log;
  bool swap_log_passes = false;
  float scale = 1.f;
  bool simulate = false;
  std::string simulator_size = "1280x720";
  EditOptions edit;
  bool compress = false;
  RunInputOptions input;
  std::string console;        // "": off (F1 still opens it over a desktop window)
  std::string console_panel;  // the panel it opens on
};



// The simulated head and the outside camera, moved by the keyboard and mouse.
struct SimulatorInput {
  HeadPose head;
  SimulatorCamera camera;
  glm::dvec2 last_cursor{0.0};
  bool dragging = false, head_dragging = false;

  // W/S forward and back, A/D sideways, Q/E down and up, left/right arrows turn the head, and
  // dragging with the middle button turns it; dragging with the left button orbits the
  // outside camera, Z/X zoom it.
  void update(const WindowContext& w, float dt) {
    const float speed = 1.0f * dt, turn = 1.2f * dt;
    const glm::vec3 forward = head.orientation * glm::vec3(0, 0, -1), side = head.orientation * glm::vec3(1, 0, 0);
    const glm::vec3 flat_forward = glm::normalize(glm::vec3(forward.x, 0.f, forward.z) + glm::vec3(0, 0, 1e-6f));
    const glm::vec3 flat_side = glm::normalize(glm::vec3(side.x, 0.f, side.z) + glm::vec3(1e-6f, 0, 0));
    if (w.key_down(GLFW_KEY_W)) head.position += speed * flat_forward;
    if (w.key_down(GLFW_KEY_S)) head.position -= speed * flat_forward;
    if (w.key_down(GLFW_KEY_D)) head.position += speed * flat_side;
    if (w.key_down(GLFW_KEY_A)) head.position -= speed * flat_side;
    if (w.key_down(GLFW_KEY_E)) head.position.y += speed;
    if (w.key_down(GLFW_KEY_Q)) head.position.y -= speed;
    if (w.key_down(GLFW_KEY_LEFT)) head.orientation = glm::angleAxis(turn, glm::vec3(0, 1, 0)) * head.orientation;
    if (w.key_down(GLFW_KEY_RIGHT)) head.orientation = glm::angleAxis(-turn, glm::vec3(0, 1, 0)) * head.orientation;
    if (w.key_down(GLFW_KEY_Z)) camera.distance = std::max(0.3f, (camera.distance > 0.f ? camera.distance : 8.f) * (1.f - dt));
    if (w.key_down(GLFW_KEY_X)) camera.distance = (camera.distance > 0.f ? camera.distance : 8.f) * (1.f + dt);
    const glm::dvec2 c = w.cursor();
    if (w.mouse_down(GLFW_MOUSE_BUTTON_MIDDLE) && head_dragging) {  // the head looks around with the mouse
      const glm::vec3 right = head.orientation * glm::vec3(1, 0, 0);
      head.orientation = glm::angleAxis(-0.005f * float(c.x - last_cursor.x), glm::vec3(0, 1, 0)) *
                         glm::angleAxis(-0.005f * float(c.y - last_cursor.y), right) * head.orientation;
    }
    head_dragging = w.mouse_down(GLFW_MOUSE_BUTTON_MIDDLE);
    if (w.mouse_down(GLFW_MOUSE_BUTTON_LEFT)) {
      if (dragging) {
        camera.yaw -= 0.01f * float(c.x - last_cursor.x);
        camera.pitch = std::clamp(camera.pitch + 0.01f * float(c.y - last_cursor.y), -1.5f, 1.5f);
      }
      dragging = true;
    } else {
      dragging = false;
    }
    last_cursor = c;
  }

  // The simulated wand: in the head's right hand; while the right mouse button is held it
  // points where the cursor is (across the window: 120 degrees left to right, 90 up to down),
  // G grabs the world, P picks the line it points at. Nothing while none of them is used.
  std::optional<SimulatedWand> wand(const WindowContext& w) const {
    const bool aim = w.mouse_down(GLFW_MOUSE_BUTTON_RIGHT), grab = w.key_down(GLFW_KEY_G), pick = w.key_down(GLFW_KEY_P);
    if (!aim && !grab && !pick) return std::nullopt;
    int fw = 0, fh = 0;
    w.framebuffer_size(fw, fh);
    const glm::dvec2 c = w.cursor();
    const float yaw = -(float(c.x) / float(std::max(fw, 1)) - 0.5f) * glm::radians(120.f);
    const float pitch = -(float(c.y) / float(std::max(fh, 1)) - 0.5f) * glm::radians(90.f);
    SimulatedWand s;
    s.pose.position = head.position + head.orientation * glm::vec3(0.25f, -0.4f, -0.2f);
    s.pose.orientation = head.orientation * glm::angleAxis(yaw, glm::vec3(0, 1, 0)) * glm::angleAxis(pitch, glm::vec3(1, 0, 0));
    const DTrackConfig d;
    s.buttons = (grab ? 1u << d.grab_button : 0u) | (pick ? 1u << d.pick_button : 0u);
    return s;
  }
};

double clock_seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string file_name(const std::string& name) {
  std::string s;
  for (char ch : name) s += std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' ? ch : '_';
  return s;
}

void write_image(const Image& img, const std::filesystem::path& dir, const std::string& stem, std::uint64_t frame);

// Every driven window's images of one frame: WINDOW (and WINDOW_right), with `eyes` every eye
// view's too (WINDOW_eyeN), each stem after `prefix`.
void write_window_images(const Display& display, const std::vector<int>& windows, const std::vector<WindowFrame>& images, const std::string& dir,
                         const std::string& prefix, bool eyes, std::uint64_t frame) {
  for (std::size_t k = 0; k < windows.size() && k < images.size(); ++k) {
    const Window& w = display.windows[std::size_t(windows[k])];
    const std::string stem = prefix + file_name(w.name.empty() ? "window_" + std::to_string(windows[k]) : w.name);
    write_image(images[k].image, dir, stem, frame);
    if (!images[k].right.pixels.empty()) write_image(images[k].right, dir, stem + "_right", frame);
    if (eyes)
      for (std::size_t e = 0; e < images[k].eye_images.size(); ++e) write_image(images[k].eye_images[e], dir, stem + "_eye" + std::to_string(e), frame);
  }
}

void write_image(const Image& img, const std::filesystem::path& dir, const std::string& stem, std::uint64_t frame) {
  char suffix[32];
  std::snprintf(suffix, sizeof suffix, "_frame_%04llu", static_cast<unsigned long long>(frame));
  write_png(dir / (stem + suffix + ".png"), img);
  write_exr(dir / (stem + suffix + ".exr"), img);
}

int simulate(const RunCommand& c, const Display& display, Session& session, GlfwSession* glfw, ConsoleMode console_as) {
  const glm::ivec2 size = parse_size_option(c.simulator_size, "--simulator-size", 16, 8192);
  const int w = size.x, h = size.y;
  std::unique_ptr<WindowContext> window;
  std::unique_ptr<HeadlessContext> headless;
  if (glfw) {
    WindowOptions o;
    o.title = "flowcave simulator: " + c.display;
    o.size = {w, h};
    std::string why;
    window = WindowContext::create(*glfw, o, &why);
    if (!window) throw std::runtime_error("cannot open the simulator window: " + why);
  } else {
    headless = HeadlessContext::create();
    std::filesystem::create_directories(c.out);
  }
  // The console over the simulator window (F1 opens it), or on its panel in the simulated room,
  // worked by the simulated wand (the right mouse button aims, P clicks, G grabs the panel).
  std::unique_ptr<ConsoleDriver> console;
  if (console_as != ConsoleMode::Off || window)
    console = std::make_unique<ConsoleDriver>(console_as == ConsoleMode::Window ? ConsoleMode::Overlay : console_as, console_as != ConsoleMode::Off, display, glfw,
                                              c.out, c.console_panel);
  if (headless) headless->make_current();  // the console's capture has a context of its own
  Renderer renderer;
  GuiPass gui;
  SimulatorView view(display, std::min(1.f, 512.f / float(std::max(display.windows[0].size.x, display.windows[0].size.y))));
  SimulatorInput input;
  input.head = display.head;
  HeadPose last_head = input.head;
  double last_time = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  std::uint64_t frames = 0;
  double last_console = 0.0;
  FrameState last_state;
  for (;; ++frames) {
    SessionInput in;
    in.close = window && (console && console->wants_keyboard() ? window->close_clicked() : window->should_close());
    // GLFW input is read here, on the main thread; the session gets it as plain events.
    const bool mouse_free = !console || !console->wants_mouse();
    if (window && mouse_free) input.update(*window, float(clock_seconds(t0) - last_time));
    if (window) last_time = clock_seconds(t0);
    if (window) in.desktop = read_desktop_input(*window), in.desktop.dragging = false;  // the left button orbits the outside camera here
    if (window && !display.input.dtrack && mouse_free) in.wand = input.wand(*window);
    if (console) {
      int fw = w, fh = h;
      if (window) window->framebuffer_size(fw, fh);
      if (frames > 0) {  // the seeding handles sit in the outside view, of the frame drawn last
        const SimulatorView::Outside o = view.outside_view(last_state, input.camera, fw, fh);
        console->set_view(o.clip_from_room * last_state.room_from_world, glm::vec4(0.f, 0.f, float(o.outside_width), float(fh)));
      }
      console->update(session, in, window ? read_gui_input(*window) : GuiInput{}, {fw, fh}, frames ? clock_seconds(t0) - last_console : 1.0 / 60.0);
      last_console = clock_seconds(t0);
      if (headless) headless->make_current();
    }
    in.head = input.head;
    if (input.head.position != last_head.position || input.head.orientation != last_head.orientation) in.moved_head = input.head;
    last_head = input.head;
    const SessionFrame f = session.next_frame(in);
    if (f.stop) break;
    last_state = f.state;
    view.set_eye_separation(f.state.eye_separation > 0.f ? f.state.eye_separation : display.stereo.eye_separation);
    renderer.set_scene(f.scene);
    renderer.set_style(*f.style);
    View style = frame_style(View(f.style->view), f.state);
    Bounds bounds = session.bounds();  // the channels' depth ranges hold the console's panel too
    if (const std::optional<RoomPanelImage> room = console ? console->room_panel() : std::nullopt) {
      style.panel_texture = gui.draw_to_texture(*room->gui);
      const glm::mat4 world_from_room = glm::inverse(f.state.room_from_world);
      for (std::size_t k = 0; k < 4; ++k) style.panel_corners[k] = glm::vec3(world_from_room * glm::vec4(room->corners[k], 1.f));
      for (const glm::vec3& p : style.panel_corners) bounds.add(p);
    }
    const std::shared_ptr<const GuiDrawList> overlay = console ? console->overlay() : nullptr;
    if (window) {
      int fw = 0, fh = 0;
      window->framebuffer_size(fw, fh);
      if (fw > 0 && fh > 0) view.draw(renderer, f.state, bounds, style, input.camera, 0, fw, fh);
      if (overlay && fw > 0 && fh > 0) gui.draw(*overlay, 0, {0, 0, fw, fh});
      window->swap_buffers();
      glfw->poll_events();
    } else {
      const Image image = view.render(renderer, f.state, bounds, style, input.camera, w, h);
      write_image(image, c.out, "simulator", f.state.frame);
      if (console) console->present(f, bounds, console_as == ConsoleMode::Room ? nullptr : &image), headless->make_current();
    }
    session.swapped();
  }
  session.report();
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("simulated %s: %zu screens, %llu frame%s %s in %.1f ms%s%s\n", c.display.c_str(), display.screens.size(),
              static_cast<unsigned long long>(frames), frames == 1 ? "" : "s", window ? "in a window" : "headless", ms, window ? "" : "; wrote ",
              window ? "" : (c.out + "/simulator_frame_0000.png").c_str());
  return 0;
}
}  // namespace

CommandRun add_run_command(CLI::App& app) {
  auto cmd = std::make_shared<RunCommand>();
  CLI::App* sub = app.add_subcommand("run", "Show the scene on a display: desktop, CAVE or tiled wall, one thread per window");
  sub->add_option("--display", cmd->display, "display file (config/displays/)")->required();
  add_scene_source_options(*sub, cmd->source);
  sub->add_option("--out", cmd->out, "headless: folder for WINDOW_frame_NNNN.png and .exr")->capture_default_str();
  sub->add_option("--frames", cmd->frames, "frames to draw (headless default 1; windows: until closed)")->check(CLI::Range(1, 1000000));
  sub->add_option("--window", cmd->window, "auto (windows where there is a display), yes, or no (headless)")
      ->capture_default_str()->check(CLI::IsMember({"auto", "yes", "no"}));
  sub->add_option("--node", cmd->node, "drive only the windows of this node (MPI rank); default: all")->check(CLI::Range(0, 4095));
  sub->add_flag("--channels", cmd->channels, "headless: also write every eye view's image");
  sub->add_option("--timestep", cmd->timestep, "a fixed-timestep clock: seconds per frame (default: real time in windows, 1/60 headless)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--scale", cmd->scale, "scale every window and viewport (0.25: a quarter of the pixels per side)")
      ->capture_default_str()->check(CLI::Range(0.01, 4.0));
  sub->add_flag("--simulate", cmd->simulate, "one window that shows the display from outside: every channel on its screen, the head as a marker");
  sub->add_option("--simulator-size", cmd->simulator_size, "size of the simulator window or image, WxH")->capture_default_str();
  sub->add_option("--swap-log", cmd->swap_log, "write one JSON line per window per swap (frame, phase, scene and style version, uploads so far); under MPI one file per rank, FILE.rankN");
  sub->add_flag("--swap-log-passes", cmd->swap_log_passes,
                "with --swap-log: each line also has gpu_ms, the window's newest GPU time per pass and draw (GL timer queries; they lag a frame or two)");
  add_edit_options(*sub, cmd->edit);
  sub->add_flag("--compress", cmd->compress, "MPI: LZ4-compress the scene broadcast");
  sub->add_option("--record", cmd->input.record, "record every input event and tracker sample (JSON lines) to play back later");
  sub->add_option("--playback", cmd->input.playback, "play back a recorded session instead of reading devices (frame-exact with --timestep)");
  sub->add_option("--navigation", cmd->input.navigation, "orbit, fly or walk (default: the display's; fly with a tracker, else orbit)")
      ->check(CLI::IsMember({"orbit", "fly", "walk"}));
  sub->add_flag("--no-devices", cmd->input.no_devices, "ignore the display's input devices and tracker");
  sub->add_option("--console", cmd->console,
                  "the operator console: auto (over a desktop window, else a window of its own), overlay, window, or room (a panel in the CAVE); "
                  "headless it is written as console_frame_NNNN.png")
      ->expected(0, 1)->default_str("auto");
  sub->add_option("--console-panel", cmd->console_panel, "the console panel shown first: Data, Seeds, Tracing, Filters, Glyphs, Colour, Appearance or View");
  return [cmd, sub]() -> int {
    if (!sub->parsed()) return -1;
    RunCommand& c = *cmd;
    // Under mpirun: rank 0 is the master, every rank drives the windows of its node.
    const std::unique_ptr<MpiSession> mpi = MpiSession::start_if_launched();
    if (mpi) {
      mpi->check_same_build(flowcave_identity());
      c.node = mpi->rank();
      if (c.simulate) mpi->abort("--simulate runs in one process, not under mpirun");
      if (!c.swap_log.empty()) c.swap_log += ".rank" + std::to_string(mpi->rank());
    }
    const Display display = scaled_display(load_display(c.display), c.scale);
    std::vector<int> windows;
    for (std::size_t i = 0; i < display.windows.size(); ++i)
      if (c.node < 0 || display.windows[i].node == c.node) windows.push_back(int(i));
    if (windows.empty() && !mpi) throw std::runtime_error(c.display + ": no window belongs to node " + std::to_string(c.node));
    std::unique_ptr<FrameTransport> transport;
    if (mpi) transport = std::make_unique<MpiTransport>(*mpi, c.compress, MpiTimeouts{display.frame_timeout, display.first_frame_timeout(), display.scene_timeout});
    else transport = std::make_unique<LocalTransport>();
    std::unique_ptr<GlfwSession> glfw;
    if (c.window != "no") {
      std::string why;
      glfw = GlfwSession::start(&why);
      if (!glfw && c.window == "yes") throw std::runtime_error("cannot open windows: " + why);
      if (!glfw) std::fprintf(stderr, "flowcave: %s; rendering headless with EGL\n", why.c_str());
    }
    const ConsoleMode console_as = console_mode(c.console, display);  // checked before the long first build
    check_console_panel(c.console_panel);
    SessionOptions o;  // the scene is the master's to say
    if (transport->is_master()) o = session_options_of(c.source);
    if (c.frames > 0) o.frames = c.frames;
    o.windows = glfw != nullptr;
    if (c.timestep > 0.0) o.timestep = c.timestep;
    o.period = c.period;
    o.input = c.input;
    apply_edit_options(c.edit, o);
    Session session(std::move(o), display, *transport);
    if (session.is_master() && session.scene()) report_color_range(*session.scene(), session.spec());
    if (c.simulate) return simulate(c, display, session, glfw.get(), console_as);
    DisplayThreads threads(display, windows, session.style()->view, glfw.get(), transport->before_swap());
    // The console, on the master: asked for, or over a desktop window where F1 opens it.
    std::unique_ptr<ConsoleDriver> console;
    if (session.is_master() && (console_as != ConsoleMode::Off || (glfw && !windows.empty())))
      console = std::make_unique<ConsoleDriver>(console_as, console_as != ConsoleMode::Off, display, glfw.get(), c.out, c.console_panel);
    auto last_frame = std::chrono::steady_clock::now();
    if (!glfw) std::filesystem::create_directories(c.out);
    std::ofstream log;
    if (!c.swap_log.empty()) log.open(c.swap_log);
    int eye_views = 0;
    for (int w : windows) eye_views += int(eye_views_of(display, w).size());
    const auto t0 = std::chrono::steady_clock::now();
    std::uint64_t frame = 0;
    std::size_t logged = 0;
    for (;; ++frame) {
      SessionInput in;
      in.close = threads.should_close();
      if (glfw) in.desktop = threads.desktop_input();  // read on this, the main, thread at the last swap
      if (console) {
        const auto now = std::chrono::steady_clock::now();
        const double dt = frame ? std::chrono::duration<double>(now - last_frame).count() : 1.0 / 60.0;
        last_frame = now;
        const glm::ivec2 size = glfw ? threads.first_window_size() : (windows.empty() ? glm::ivec2(960, 720) : display.windows[std::size_t(windows[0])].size);
        console->update(session, in, glfw ? threads.gui_input() : GuiInput{}, console_as == ConsoleMode::Window && !glfw ? glm::ivec2(960, 720) : size, dt);
      }
      const SessionFrame f = session.next_frame(in);
      if (f.stop) break;
      const bool screenshot = glfw && console && console->take_screenshot();
      if (screenshot) threads.capture_next_frame();
      threads.set_escape_closes(!console || !console->wants_keyboard());
      threads.draw_frame(f.state, f.scene, f.style, console ? console->overlay() : nullptr, console ? console->room_panel() : std::nullopt);
      if (screenshot) {  // every window's image and every eye view's, as headless runs write them
        std::filesystem::create_directories(c.out);
        write_window_images(display, windows, threads.last_frames(), c.out, "screenshot_", true, f.state.frame);
        console->console().say("screenshot: wrote " + c.out + "/screenshot_*_frame_" + std::to_string(f.state.frame) + " (PNG and EXR)");
      }
      session.swapped();
      if (console) {
        std::vector<WindowTiming> timings;
        const std::vector<PassTimes> times = threads.pass_times();
        for (std::size_t k = 0; k < times.size() && k < windows.size(); ++k) {
          const Window& w = display.windows[std::size_t(windows[k])];
          timings.push_back({w.name.empty() ? "window " + std::to_string(windows[k]) : w.name, times[k].draws, ran_passes(times[k], false), times[k].total_ms()});
        }
        console->set_timings(std::move(timings));
      }
      if (console && glfw) console->present(f, session.bounds());
      if (!glfw) {
        const std::vector<WindowFrame> images = threads.last_frames();
        if (console) console->present(f, session.bounds(), console_as == ConsoleMode::Overlay && !images.empty() ? &images[0].image : nullptr);
        write_window_images(display, windows, images, c.out, "", c.channels, f.state.frame);
      }
      if (log.is_open()) {
        const std::vector<SwapRecord> swaps = threads.swaps();
        for (; logged < swaps.size(); ++logged) {
          const SwapRecord& s = swaps[logged];
          nlohmann::json line{{"window", s.window}, {"frame", s.frame}, {"phase", s.phase}, {"scene_version", s.scene_version}, {"style_version", s.style_version},
                              {"uploads", s.uploads}};
          if (c.swap_log_passes && s.gpu.draws) {
            nlohmann::json gpu{{"draws", s.gpu.draws}, {"total", s.gpu.total_ms() / s.gpu.draws}};
            for (const auto& [pass, ms] : ran_passes(s.gpu, true)) gpu[pass] = ms;
            line["gpu_ms"] = std::move(gpu);
          }
          log << line.dump() << "\n";
        }
        log.flush();
      }
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    session.report();
    if (mpi) std::printf("rank %d of %d: ", mpi->rank(), mpi->size());
    std::printf("ran %s: %zu window%s, %d eye view%s, %llu frame%s %s in %.1f ms (%.1f ms per frame)%s%s\n", c.display.c_str(), windows.size(),
                windows.size() == 1 ? "" : "s", eye_views, eye_views == 1 ? "" : "s", static_cast<unsigned long long>(frame), frame == 1 ? "" : "s",
                glfw ? "in windows" : "headless", ms, frame ? ms / double(frame) : 0.0, glfw ? "" : "; wrote ", glfw ? "" : c.out.c_str());
    return 0;
  };
}

}  // namespace fc

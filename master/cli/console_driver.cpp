#include "master/cli/console_driver.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "config/input_config.h"
#include "core/scene.h"
#include "master/io/file_bytes.h"
#include <epoxy/gl.h>

#include "renderer/gl/headless_context.h"
#include "renderer/gl/window_context.h"
#include "renderer/gui_pass.h"
#include "renderer/display_frame.h"
#include "renderer/renderer.h"
#include "renderer/simulator_view.h"
#include "renderer/image.h"

namespace fc {

ConsoleMode console_mode(const std::string& option, const Display& display) {
  if (option.empty()) return ConsoleMode::Off;
  if (option == "overlay") return ConsoleMode::Overlay;
  if (option == "window") return ConsoleMode::Window;
  if (option == "room") return ConsoleMode::Room;
  if (option == "auto") return display.windows.size() == 1 && !display.wall ? ConsoleMode::Overlay : ConsoleMode::Window;
  throw std::invalid_argument("--console: \"" + option + "\" is not auto, overlay, window or room");
}

namespace {
int panel_index(const std::string& panel) {
  auto lower = [](std::string t) {
    for (char& ch : t) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    return t;
  };
  for (int p = 0; p < kConsolePanelCount; ++p)
    if (lower(kConsolePanelNames[p]) == lower(panel)) return p;
  throw std::invalid_argument("--console-panel: \"" + panel + "\" is not one of Data, Seeds, Tracing, Filters, Glyphs, Colour, Appearance, View");
}
}  // namespace

void check_console_panel(const std::string& panel) {
  if (!panel.empty()) panel_index(panel);
}

ConsoleDriver::ConsoleDriver(ConsoleMode mode, bool visible, const Display& display, GlfwSession* glfw, std::filesystem::path out, const std::string& panel)
    : mode_(mode), visible_(visible), out_(std::move(out)), console_(mode == ConsoleMode::Room ? 2.f : 1.f),
      buttons_(display.input.dtrack.value_or(DTrackConfig{})) {
  if (mode_ == ConsoleMode::Room) room_.emplace(default_room_panel(display));
  display_ = display;
  if (!panel.empty()) console_.select(ConsolePanel(panel_index(panel)));
  if (mode_ == ConsoleMode::Off) return;
  if (glfw && mode_ == ConsoleMode::Window) {
    WindowOptions o;
    o.title = "flowcave console";
    o.size = {960, 720};
    std::string why;
    window_ = WindowContext::create(*glfw, o, &why);
    if (!window_) throw std::runtime_error("cannot open the console window: " + why);
    pass_ = std::make_unique<GuiPass>();
    preview_renderer_ = std::make_unique<Renderer>();
    preview_ = std::make_unique<SimulatorView>(display_, 0.2f);
    window_->release_current();
  } else if (!glfw) {
    headless_ = HeadlessContext::create();
    pass_ = std::make_unique<GuiPass>();
    if (mode_ == ConsoleMode::Window) preview_renderer_ = std::make_unique<Renderer>(), preview_ = std::make_unique<SimulatorView>(display_, 0.2f);
    std::filesystem::create_directories(out_);
  }
}

ConsoleDriver::~ConsoleDriver() {
  if (window_) window_->make_current();
  if (headless_) headless_->make_current();
  pass_.reset();  // its GL objects go while their context is current
  preview_.reset();
  preview_renderer_.reset();
  if (window_) window_->release_current();
}

void ConsoleDriver::update(Session& session, SessionInput& in, GuiInput gui, glm::ivec2 size, double dt) {
  if (window_) {
    gui = read_gui_input(*window_);
    int w = 0, h = 0;
    window_->framebuffer_size(w, h);
    size = {w, h};
  }
  // F1 or Tab shows and hides the console drawn over a window (Tab only while no text field
  // of it has the keyboard).
  const bool toggle = gui.held(kGuiF1) || (gui.held(kGuiTab) && !wants_keyboard_);
  if (toggle && !toggle_was_down_ && mode_ != ConsoleMode::Window && mode_ != ConsoleMode::Room) visible_ = !visible_;
  toggle_was_down_ = toggle;
  if (room_) {  // the wand's ray on the panel is the mouse; pick clicks, grab carries it
    gui = GuiInput{};
    if (const std::optional<WandSample>& w = session.wand()) {
      RoomWand wand;
      wand.position = w->pose.position;
      wand.orientation = w->pose.orientation;
      wand.pick = (w->buttons >> buttons_.pick_button) & 1u;
      wand.grab = (w->buttons >> buttons_.grab_button) & 1u;
      wand.joystick = w->joystick;
      gui = room_->update(wand);
    }
    size = room_->panel().pixels;
    in.wand_on_console = gui.mouse.x >= 0.f || room_->grabbing();
  }
  if (!visible_ || !session.is_master()) {
    drawn_.reset();
    return;
  }
  ConsoleState s;
  s.spec = session.spec();
  s.built_spec = session.built_spec();
  s.line_attributes = session.line_attributes();
  s.rebuilding = session.rebuilding();
  if (const std::optional<BuildProgress> p = session.build_progress()) s.progress_stage = p->stage, s.progress_done = p->done, s.progress_total = p->total;
  s.scene_version = session.scene() ? session.scene()->version : 0;
  s.style_version = session.style() ? session.style()->version : 0;
  s.triangles = session.scene() ? triangle_count(*session.scene()) : 0;
  s.color_range = session.scene() ? session.scene()->color_range : ValueRange{};
  if (session.scene()) {
    const Bounds domain = framing_bounds(*session.scene());
    if (!domain.empty) s.domain_lo = domain.lo, s.domain_hi = domain.hi;
  }
  s.frame_ms = 1000.0 * dt;
  s.timings = timings_;
  if (last_state_) s.frame = last_state_->frame + 1;
  if (RunNavigation* n = session.navigation()) s.navigation = n->mode_name(), s.speed = n->speed();
  if (const std::optional<Session::RecordingStatus> r = session.recording()) s.recording = r->path, s.recording_from = r->from_frame, s.recorded_events = r->events;
  s.eye_separation = session.eye_separation();
  s.stereo = session.stereo_mode_name();
  // Over a one-window display, the seeding handles sit in that window's (first) eye view.
  if (view_) {
    s.clip_from_world = view_->first;
    s.viewport = view_->second;
  } else if ((mode_ == ConsoleMode::Overlay || mode_ == ConsoleMode::Off) && display_.windows.size() == 1 && last_state_) {
    const Window& w = display_.windows[0];
    const std::vector<EyeView> views = eye_views(w, display_.stereo);
    if (!views.empty()) {
      const EyeView& ev = views[0];
      const View v = eye_view(display_, w, ev, HeadPose{last_state_->head_position, last_state_->head_orientation}, last_state_->room_from_world,
                              last_bounds_, View{});
      s.clip_from_world = v.projection * v.view;
      s.viewport = glm::vec4(float(ev.viewport.x), float(size.y - ev.viewport.y - ev.viewport.w), float(ev.viewport.z), float(ev.viewport.w));
    }
  }
  ConsoleFrame f = console_.frame(s, gui, size, float(dt));
  wants_keyboard_ = f.wants_keyboard;
  wants_mouse_ = f.wants_mouse;
  if (!f.edit.is_null()) console_.show_outcome(session.edit(f.edit).to_json());
  if (!f.actions.view_settings.is_null()) console_.show_outcome(session.set_view(f.actions.view_settings).to_json());

  if (f.actions.save_scene) {
    try {
      const std::string text = to_json(session.spec()).dump(2) + "\n";
      write_file_atomic(*f.actions.save_scene, [&](std::ostream& o) { o << text; });
      console_.say("saved the scene to " + *f.actions.save_scene);
    } catch (const std::exception& e) {
      console_.say(std::string("save: ") + e.what());
    }
  }
  if (f.actions.export_preset) {
    try {
      const std::string text = f.actions.export_preset->second.dump(2) + "\n";
      write_file_atomic(f.actions.export_preset->first, [&](std::ostream& o) { o << text; });
      console_.say("exported the colour map to " + f.actions.export_preset->first);
    } catch (const std::exception& e) {
      console_.say(std::string("export: ") + e.what());
    }
  }
  if (f.actions.start_recording) {
    const std::string why = session.start_recording(*f.actions.start_recording);
    console_.say(why.empty() ? "recording to " + *f.actions.start_recording + " from the next frame" : "record: " + why);
  }
  if (f.actions.stop_recording) {
    const std::optional<Session::RecordingStatus> r = session.recording();
    session.stop_recording();
    if (r) console_.say("recorded " + r->path + ": play it back with flowcave run --playback " + r->path);
  }
  if (f.actions.screenshot) screenshot_ = true;
  if (mode_ == ConsoleMode::Overlay || mode_ == ConsoleMode::Off) {
    if (f.wants_mouse) in.desktop.dragging = false, in.wand.reset();
    if (f.wants_keyboard) in.desktop.keys = 0;
  }
  // The view's buttons act as keys would (and are recorded as them).
  if (f.actions.reset_view) in.desktop.keys |= kKeyHome;
  if (f.actions.next_navigation_mode) in.desktop.keys |= kKeyNextMode;
  drawn_ = std::make_shared<const GuiDrawList>(std::move(f.draw));
}

std::optional<RoomPanelImage> ConsoleDriver::room_panel() const {
  if (!room_ || !drawn_) return std::nullopt;
  return RoomPanelImage{drawn_, room_->panel().corners()};
}

std::shared_ptr<const GuiDrawList> ConsoleDriver::overlay() const {
  return (mode_ == ConsoleMode::Overlay || mode_ == ConsoleMode::Off) && !headless_ ? drawn_ : nullptr;
}

void ConsoleDriver::present(const SessionFrame& sf, const Bounds& bounds, const Image* under) {
  last_state_ = sf.state;
  last_bounds_ = bounds;
  if (!drawn_) return;
  const std::uint64_t frame = sf.state.frame;
  // The preview: the display from outside, beside the panels (the simulator's view).
  auto preview_style = [&] {
    preview_renderer_->set_scene(sf.scene);
    if (sf.style) preview_renderer_->set_style(*sf.style);
    return frame_style(View(sf.style ? sf.style->view : RenderStyle{}), sf.state);
  };
  if (window_) {
    window_->make_current();
    int w = 0, h = 0;
    window_->framebuffer_size(w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, w, h);
    glClearColor(0.08f, 0.08f, 0.1f, 1.f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (preview_ && sf.scene && w > 0 && h > 0) preview_->draw(*preview_renderer_, sf.state, bounds, preview_style(), SimulatorCamera{}, 0, w, h);
    pass_->draw(*drawn_, 0, {0, 0, w, h});
    window_->swap_buffers();
    window_->release_current();
  } else if (headless_) {
    headless_->make_current();
    pass_->draw_to_texture(*drawn_);
    Image gui = pass_->capture_texture();
    Image image;
    if (under && under->width == gui.width && under->height == gui.height) {
      image = *under;
      image.depth.clear();
    } else if (preview_ && sf.scene) {
      image = preview_->render(*preview_renderer_, sf.state, bounds, preview_style(), SimulatorCamera{}, gui.width, gui.height);
    } else {
      image.width = gui.width, image.height = gui.height;
      image.pixels.assign(gui.pixels.size(), glm::vec4(0.01f, 0.01f, 0.015f, 1.f));
    }
    composite_gui(image, gui);
    char name[64];
    std::snprintf(name, sizeof name, "console_frame_%04llu.png", static_cast<unsigned long long>(frame));
    write_png(out_ / name, image);
  }
}

}  // namespace fc

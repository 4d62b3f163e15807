#pragma once
// The operator console in a running session (flowcave run --console): gives the console the
// session's state each frame, applies the edit it gives back through Session::edit (showing
// refused ones in its log), carries out its other requests (save the scene, export a preset,
// reset the view), and keeps its mouse and keys away from navigation. Where it appears:
// over the desktop or simulator window (F1 or Tab toggles it), in a window of its own beside
// a wall, or headless as DIR/console_frame_NNNN.png.
#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "console/console.h"
#include "console/room_panel.h"
#include "core/gui_draw_list.h"
#include "master/session/session.h"

namespace fc {

class GlfwSession;
class HeadlessContext;
class WindowContext;
class GuiPass;
class Renderer;
class SimulatorView;

enum class ConsoleMode { Off, Overlay, Window, Room };
// "" (not asked for), "auto" (over the window of a one-window display, else its own window),
// "overlay", "window", "room". Throws std::invalid_argument for other names.
ConsoleMode console_mode(const std::string& option, const Display& display);
// Throws std::invalid_argument unless `panel` is empty or a panel's name (any case).
void check_console_panel(const std::string& panel);

class ConsoleDriver {
 public:
  // `glfw`: windows are open (the console's own window is made here, in Window mode); else
  // headless, writing its image to `out` each frame when `capture`.
  ConsoleDriver(ConsoleMode mode, bool visible, const Display& display, GlfwSession* glfw, std::filesystem::path out, const std::string& panel);
  ~ConsoleDriver();
  ConsoleDriver(const ConsoleDriver&) = delete;
  ConsoleDriver& operator=(const ConsoleDriver&) = delete;

  // One frame of the console before session.next_frame: `gui` is what its window gave (its
  // own, or the one it is drawn over), `size` that area's pixels. Edits go to the session now;
  // `in` loses the mouse and keys the console took, and gains Home when it resets the view.
  void update(Session& session, SessionInput& in, GuiInput gui, glm::ivec2 size, double dt);
  // What to draw over the window this frame (null: nothing).
  std::shared_ptr<const GuiDrawList> overlay() const;
  // The panel in the room to draw in every channel this frame (Room mode).
  std::optional<RoomPanelImage> room_panel() const;
  // After the frame is drawn: the console's own window is drawn and swapped, or headless its
  // image written as console_frame_NNNN.png.
  // `under`: headless, the window image the console is drawn over. In Window mode (a window of
  // its own, or headless without `under`) the console is drawn over a small mono preview of
  // the display from outside, every channel as the head sees it (`frame` drawn).
  void present(const SessionFrame& frame, const Bounds& bounds, const struct Image* under = nullptr);
  bool visible() const { return visible_; }
  // The console asked for a screenshot of every channel (once).
  bool take_screenshot() { return std::exchange(screenshot_, false); }
  // The 3D view the console is drawn over, where it is not the display's one window (the
  // simulator's outside view): the seeding handles sit in it.
  void set_view(const glm::mat4& clip_from_world, const glm::vec4& viewport) { view_ = std::make_pair(clip_from_world, viewport); }
  // The GPU pass times of the master's windows, shown in the View panel.
  void set_timings(std::vector<WindowTiming> timings) { timings_ = std::move(timings); }
  // The console had the mouse (or the keyboard) in its last frame: not the view's then.
  bool wants_mouse() const { return visible_ && wants_mouse_; }
  bool wants_keyboard() const { return visible_ && wants_keyboard_; }
  ConsoleMode mode() const { return mode_; }
  Console& console() { return console_; }

 private:
  ConsoleMode mode_;
  bool visible_;
  std::filesystem::path out_;
  Console console_;
  std::shared_ptr<const GuiDrawList> drawn_;
  bool toggle_was_down_ = false, wants_keyboard_ = false, wants_mouse_ = false, screenshot_ = false;
  std::unique_ptr<WindowContext> window_;     // Window mode with a display
  std::unique_ptr<HeadlessContext> headless_;  // headless capture
  std::unique_ptr<GuiPass> pass_;
  std::unique_ptr<Renderer> preview_renderer_;  // Window mode: the preview, in the console's context
  std::unique_ptr<SimulatorView> preview_;
  std::optional<RoomPanelControl> room_;  // Room mode: the panel and its wand
  DTrackConfig buttons_;                  // which flystick buttons pick and grab
  Display display_;
  std::vector<WindowTiming> timings_;
  std::optional<std::pair<glm::mat4, glm::vec4>> view_;
  std::optional<FrameState> last_state_;  // the frame drawn last, and its bounds: the view the handles sit in
  Bounds last_bounds_;
};

}  // namespace fc

#pragma once
// The operator console (Dear ImGui): panels for every setting of the scene, drawn over the
// desktop or simulator window, in a window of its own beside a wall, or on a panel in the CAVE.
// It is a producer of edits and a viewer of the session's state, nothing else (DESIGN.md,
// "Sessions change while they run"): each frame it is given the current spec and state, and
// gives back at most one edit (a JSON merge patch: the difference between the spec its widgets
// left and the one it was given), the requests that are not edits (save, capture, reset the
// view), whether it wants the mouse and keyboard, and its drawing as plain data.
//
// Dear ImGui keeps a current context in a global; every call here makes this console's
// context current first, so several consoles (and tests) can live side by side.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <nlohmann/json.hpp>

#include "config/scene_spec.h"
#include "core/gui_draw_list.h"
#include "core/gui_input.h"
#include "core/line_set.h"

namespace fc {

// The GPU time of one window's passes in a recent frame (the master's own windows).
struct WindowTiming {
  std::string window;
  int draws = 0;  // eye views drawn
  std::vector<std::pair<std::string, double>> passes;  // (pass, ms) for the passes that ran
  double total_ms = 0;
};

// What the console shows of the session.
struct ConsoleState {
  SceneSpec spec;        // with every applied edit
  SceneSpec built_spec;  // what the scene drawn was built from
  std::shared_ptr<const std::vector<Attribute>> line_attributes;  // per line, unfiltered (histograms)
  bool rebuilding = false;
  std::string progress_stage;  // of the rebuild in flight
  std::int64_t progress_done = 0, progress_total = 0;
  std::uint64_t frame = 0, scene_version = 0, style_version = 0;
  double frame_ms = 0.0;  // the last frame's time
  std::size_t triangles = 0;
  ValueRange color_range;  // the scene's colour attribute and the ranges its values span
  std::string navigation;  // the navigation mode, as the session says it
  std::string recording;              // the file the session records into; empty: none
  std::uint64_t recording_from = 0;   // its first frame
  std::size_t recorded_events = 0;
  std::string scene_file = "scene.json";  // where "save" writes by default
  std::vector<WindowTiming> timings;
  float eye_separation = 0.064f;  // in use (metres)
  std::string stereo = "mono";    // in use
  float speed = 0.f;              // navigation speed (0: no navigation)
  // The 3D view the console is drawn over (desktop window): clip coordinates from world, and
  // where its viewport is in the console's pixels (x0, y0 from the top left, width, height).
  // With it the Seeds panel puts handles on the rake, plane and box to drag.
  std::optional<glm::mat4> clip_from_world;
  glm::vec3 domain_lo{0.f}, domain_hi{1.f};  // the data's box (world): new rakes and planes go in it
  glm::vec4 viewport{0.f};
};

// Requests that are not edits of the scene, for the session's owner to carry out.
struct ConsoleActions {
  bool reset_view = false;
  bool next_navigation_mode = false;
  nlohmann::json view_settings;  // null, or {"eye_separation", "stereo", "speed"}: Session::set_view
  bool screenshot = false;          // PNG + EXR of every channel, next frame
  std::optional<std::string> save_scene;  // write the spec as a scene file here
  std::optional<std::pair<std::string, nlohmann::json>> export_preset;  // a ParaView preset file
  std::optional<std::string> start_recording;  // Session::start_recording into this file
  bool stop_recording = false;
};

struct ConsoleFrame {
  nlohmann::json edit;  // null: none this frame
  ConsoleActions actions;
  bool wants_mouse = false, wants_keyboard = false;
  GuiDrawList draw;
};

enum class ConsolePanel { Data, Seeds, Tracing, Filters, Glyphs, Colour, Appearance, View, Volume };
inline constexpr const char* kConsolePanelNames[] = {"Data", "Seeds", "Tracing", "Filters", "Glyphs", "Colour", "Appearance", "View", "Volume"};
inline constexpr int kConsolePanelCount = 9;

class Console {
 public:
  // `scale` scales the font and every widget (the CAVE panel's texture is drawn larger).
  explicit Console(float scale = 1.f);
  ~Console();
  Console(const Console&) = delete;
  Console& operator=(const Console&) = delete;

  // One frame of the console over an area of `size` pixels, `dt` seconds after the last one.
  ConsoleFrame frame(const ConsoleState& state, const GuiInput& input, glm::ivec2 size, float dt);
  // What became of the last edit (EditOutcome::to_json()): refused ones go to the log shown.
  void show_outcome(const nlohmann::json& outcome);
  // A line for the log (a failed save, a preset that could not be read).
  void say(const std::string& message);
  const std::vector<std::string>& log() const;
  // Opens `panel` in the next frame (tests, the command line's --console-panel).
  void select(ConsolePanel panel);
  // Where the widget labelled `id` was drawn in the last frame (x0, y0, x1, y1 from the top
  // left): tests aim synthetic input by it. Items of a combo's open list are "combo/item".
  std::optional<glm::vec4> item_rect(const std::string& id) const;

  struct Memory;  // the widgets' own state across frames (text fields, the selected vertex)
 private:
  ConsoleFrame frame_once(const ConsoleState& state, const GuiInput& input, glm::ivec2 size, float dt);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fc

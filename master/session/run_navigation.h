#pragma once
// The master's head and navigation per frame for `flowcave run`: from the input session (the
// display's devices and tracker, or a recording played back, optionally recorded again) when
// there is one, else the demo's scene turning once per animation cycle. It also keeps the
// latency figures: DTrack's own, and a packet's arrival to the swap of the frame that used it.
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "config/display.h"
#include "core/line_set.h"
#include "core/scene.h"
#include "master/input/desktop_controls.h"
#include "master/input/input_session.h"
#include "master/input/navigation.h"

namespace fc {

struct RunInputOptions {
  std::string record, playback;  // files; empty: none
  std::string navigation;        // orbit, fly or walk over the display's; empty: the display's
  bool no_devices = false;       // ignore the display's devices (a desktop replaying a CAVE session)
  std::optional<int> tracker_port;
};

class RunNavigation {
 public:
  // `turns_per_frame`: the demo turn without input (0: one turn per animation cycle, by phase).
  RunNavigation(const RunInputOptions& options, const Display& display, const Bounds& scene_bounds, double turns_per_frame);
  ~RunNavigation();

  struct Frame {
    glm::mat4 room_from_world{1.f};
    HeadPose head;
    std::optional<HeadPose> wand;  // the tracked wand, in the room
    std::uint32_t wand_buttons = 0;  // numbered as the flystick's
    float wand_joystick = 0.f;       // its forward axis
  };
  // `head`: the head when nothing tracks it (the display's, or the simulator's).
  // `moved_head`: the simulator's head when it moved this frame (recorded and played back).
  // `wand_on_console`: the wand works the operator console's panel this frame, so its buttons
  // and joystick do not navigate (or pick).
  Frame frame(std::uint64_t frame, double time, float phase, const HeadPose& head, const SixAxis& keys = {},
              const std::optional<SimulatedWand>& wand = {}, const std::optional<HeadPose>& moved_head = {}, bool wand_on_console = false);
  // The frame just made has been swapped: its tracker packet's latency is complete.
  void swapped();
  // The scene picking reads (and the lines as numbered in it, when it holds them unsplit).
  void set_scene(std::shared_ptr<const Scene> scene, std::shared_ptr<const LineSet> lines) { scene_ = std::move(scene), lines_ = std::move(lines); }
  std::optional<std::uint64_t> playback_frames() const;
  // One line on the terminal: events, drops, latencies (median, p99).
  void report() const;

  struct Latencies {
    std::vector<double> tracker, packet_to_swap;  // seconds
  };
  const Latencies& latencies() const { return latencies_; }
  InputSession* session() { return session_.get(); }
  // The session's own events (edits, rebuilt scenes) go into the recording with the input, and
  // come back from a recording played back.
  void record(const InputEvent& event);
  bool recording() const { return recorder_ != nullptr; }
  // Records from `frame` on into `path` (throws std::runtime_error naming it): the header says
  // where it starts (`start`'s frame, time and scene, and the navigation now), then the input
  // held now. A turning demo stops turning where it is, as when keys take over.
  void start_recording(const std::string& path, RecordingStart start, float phase);
  // Ends the recording with the last frame drawn; the file is complete once this returns.
  void stop_recording();
  const std::string& recording_path() const { return recording_path_; }
  std::size_t recorded_events() const;
  // The navigation mode now (orbit, fly, walk), once input has taken over from the demo.
  std::string mode_name() const;
  // Scene radii per second at full deflection, from now on.
  void set_speed(float speed);
  float speed() const;
  const std::vector<InputEvent>& played_session_events() const { return session_events_; }

 private:
  std::unique_ptr<InputSession> session_;
  std::unique_ptr<InputRecorder> recorder_;
  std::optional<Navigation> navigation_;
  glm::mat4 home_{1.f};
  glm::vec3 pivot_{0.f};
  double turns_per_frame_ = 0.0;
  double last_time_ = 0.0;
  std::optional<std::chrono::steady_clock::time_point> pending_arrival_;
  std::shared_ptr<const Scene> scene_;
  std::shared_ptr<const LineSet> lines_;
  std::vector<InputEvent> session_events_, console_events_;  // of the recording played back
  std::size_t next_console_ = 0;
  bool on_console_ = false;  // the wand works the console's panel
  std::string recording_path_;
  std::uint64_t last_frame_ = 0;  // the last frame made, and its time
  double last_frame_time_ = 0.0;
  float scene_radius_ = 1.f;
  glm::vec3 centre_{0.f};
  InputConfig config_;
  Latencies latencies_;
  // A head behind a screen or on it: said once per screen (the renderers see from just in
  // front of it, renderer/channel_frustum.h).
  void check_head_inside(const HeadPose& head);
  glm::mat4 demo_room_from_world(std::uint64_t frame, float phase) const;
  // Input takes over from the demo with the world where the demo has it.
  void take_over(const glm::mat4& room_from_world, double time);
  Frame frame_of_input(std::uint64_t frame, double time, float phase, const HeadPose& head, const SixAxis& keys,
                       const std::optional<SimulatedWand>& wand, const std::optional<HeadPose>& moved_head, bool wand_on_console);
  std::vector<Screen> screens_;
  Stereo stereo_;
  std::vector<bool> head_outside_;
};

// The median and the 99th percentile of `samples` (0 when empty).
std::pair<double, double> median_and_p99(std::vector<double> samples);

}  // namespace fc

#pragma once
// The input of a session, frame by frame: the configured devices read live (SpaceMouse and
// gamepad through hidapi, hot-plugged; DTrack over UDP) or a recording played back, every
// event going through the same parsers, optionally recorded. A frame's input is the six
// navigation axes (devices and desktop keys summed), the tracked head and wand in the room,
// and the buttons' actions. Bad reports and packets are dropped and counted, never applied
// half; a tracker that goes silent holds its last pose and says so once.
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "config/input_config.h"
#include "master/input/dtrack.h"
#include "master/input/hid_devices.h"
#include "master/input/hid_reports.h"
#include "master/input/input_recording.h"
#include "master/input/navigation.h"

namespace fc {

struct InputFrame {
  NavigationInput navigation;          // dt and head left to the caller's clock and display
  std::optional<HeadPose> head;        // the tracked head, when there is a tracker
  std::optional<double> tracker_latency;  // seconds, as DTrack reports it for its last packet
  // When the newest tracker packet this frame uses arrived (live only).
  std::optional<std::chrono::steady_clock::time_point> packet_arrival;
  // The flystick's buttons (or the simulated wand's) and its joystick's forward axis, raw:
  // what the operator console on a panel in the room is worked with.
  std::uint32_t flystick_buttons = 0;
  float joystick_forward = 0.f;
};

struct SimulatedWand {
  HeadPose pose;
  std::uint32_t buttons = 0;  // numbered as the flystick's (the DTrack config's grab, reset, pick buttons)
  bool operator==(const SimulatedWand& o) const {
    return pose.position == o.pose.position && pose.orientation == o.pose.orientation && buttons == o.buttons;
  }
};

struct InputStats {
  std::size_t tracker_packets = 0, tracker_dropped = 0;
  std::size_t hid_reports = 0, hid_dropped = 0;
  std::string last_drop;  // why the last packet or report was dropped
};

class InputSession {
 public:
  using Log = std::function<void(const std::string&)>;
  // Live: opens the configured devices (`hid` may be null: no HID devices then) and the
  // tracker's UDP port (`tracker_port` overrides the config's; 0 picks a free one).
  InputSession(const InputConfig& config, std::unique_ptr<HidBackend> hid, Log log, std::optional<int> tracker_port = {});
  // Playback of a recording: no device is opened.
  InputSession(const InputConfig& config, InputRecording recording, Log log);
  ~InputSession();

  // From now on every event goes to `recorder` as well (null: no longer recorded).
  void record_to(InputRecorder* recorder) { recorder_ = recorder; }
  // The input held now, as the events that make it up, for a recording that starts here: the
  // tracked (or the simulator's) head, the wand with its buttons, the desktop keys' axes. Held
  // buttons are left out (their press would act again); HID devices' axes come back with
  // their next reports.
  std::vector<InputEvent> held_input(std::uint64_t frame, double time) const;
  // Everything that came in for `frame` (at clock `time`), with the desktop's keys.
  // `wand` and `head`: the desktop simulator's, while they move (the wand with flystick buttons).
  InputFrame poll(std::uint64_t frame, double time, const SixAxis& keys = {}, const std::optional<SimulatedWand>& wand = {},
                  const std::optional<HeadPose>& head = {});
  const InputStats& stats() const { return stats_; }
  int tracker_port() const { return udp_ ? udp_->port() : 0; }
  bool playing_back() const { return recording_.has_value(); }
  std::uint64_t recording_frames() const { return recording_ ? recording_->last_frame() + 1 : 0; }

 private:
  void apply(const InputEvent& event, std::optional<std::chrono::steady_clock::time_point> arrival);
  void drop(const std::string& why, bool tracker);

  InputConfig config_;
  Log log_;
  std::unique_ptr<HidBackend> hid_;
  std::unique_ptr<HotplugDevice> spacemouse_device_, gamepad_device_;
  std::unique_ptr<UdpReceiver> udp_;
  std::optional<InputRecording> recording_;
  std::size_t next_event_ = 0;
  InputRecorder* recorder_ = nullptr;
  InputStats stats_;
  // What the events so far add up to.
  SpaceMouseCounts spacemouse_;
  SixAxis gamepad_, keys_, last_keys_;
  std::optional<SimulatedWand> last_wand_;
  std::optional<HeadPose> head_, wand_;
  std::uint32_t flystick_buttons_ = 0;
  std::vector<float> joystick_;
  std::optional<double> latency_, last_tracker_time_;
  std::optional<std::chrono::steady_clock::time_point> arrival_;
  bool said_silent_ = false;
  std::uint32_t held_before_ = 0;  // actions held in the last frame (bit per InputAction)
};

}  // namespace fc

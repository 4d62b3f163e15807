#pragma once
// Every input event and tracker sample of a session with its frame and time, as JSON lines:
//   {"flowcave_input_recording": 1}
//   {"frame": 12, "time": 0.2, "source": "dtrack", "data": "fr 1203\n6d 1 [0 1.000][...]..."}
//   {"frame": 12, "time": 0.2, "source": "spacemouse", "data": "01f4ff0a0000..."}   (hex)
// Sources: "spacemouse" and "gamepad" (raw HID reports, hex), "dtrack" (the packet as it
// came), "keys" (the desktop's six axes and buttons: "tx ty tz rx ry rz buttons"), "wand" (a
// simulated wand in the room: "x y z qw qx qy qz buttons", flystick button numbering), "head"
// (the simulator's head: "x y z qw qx qy qz"), "edit" (an edit of the scene, a JSON merge patch)
// "rebuilt" (the frame a rebuilt scene was first drawn: played back, it is drawn there
// too, so a session with geometry edits replays frame for frame), "view" (Session::set_view)
// "console" ("1" from the frame the wand works the operator console's panel, "0" from the
// frame it no longer does: its buttons do not navigate meanwhile) and "end" (the last frame recorded, so playback draws as many). Played back, the events of a
// frame go through the same parsers as live ones, so a session replays frame for frame with
// the fixed-timestep clock.
//
// A recording started while a session runs (the console's View panel) says in its first line
// where it starts: {"flowcave_input_recording": 1, "start": {"frame": 600, "time": 10.0,
// "previous_time": 9.983, "scene": {...the scene spec drawn...}, "navigation": {"home": [16 numbers], "navigation":
// [16], "centre": [3], "radius": r, "speed": s, "mode": "orbit"}}}; played back, the session
// starts at that frame, time, scene and view instead of the command line's.
#include <cstdint>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "master/input/navigation.h"

namespace fc {

enum class InputSource { SpaceMouse, Gamepad, DTrack, Keys, Wand, Head, Edit, Rebuilt, View, Console, End };
const char* input_source_name(InputSource source);

struct InputEvent {
  std::uint64_t frame = 0;
  double time = 0.0;
  InputSource source = InputSource::Keys;
  std::string data;  // HID reports as raw bytes (hex in the file), packets and key lines as text
  bool operator==(const InputEvent&) const = default;
};

// Writes events as they come (flushed every frame, so a crash keeps what was recorded); the
// file is written under a temporary name and renamed over `path` when the recorder closes.
// Where a recording made mid-session starts.
struct RecordingStart {
  std::uint64_t frame = 0;
  double time = 0.0;
  double previous_time = 0.0;  // of the frame before, as navigation saw it (its first step)
  nlohmann::json scene;  // a scene spec's JSON (config/scene_spec.h), read by the session
  NavigationState navigation;
};

class InputRecorder {
 public:
  // Throws std::runtime_error naming the file.
  explicit InputRecorder(std::string path, const std::optional<RecordingStart>& start = {});
  ~InputRecorder();
  void record(const InputEvent& event);
  void end_frame();
  std::size_t events() const { return events_; }

 private:
  std::string path_, temporary_;
  std::ofstream out_;
  std::size_t events_ = 0;
};

// A whole recording, read and checked up front: errors name the file and line.
struct InputRecording {
  std::optional<RecordingStart> start;  // none: from frame 0 of the command line's scene
  std::vector<InputEvent> events;       // in frame order
  std::uint64_t last_frame() const { return events.empty() ? 0 : events.back().frame; }
};
InputRecording read_input_recording(const std::string& path);
// Its first line only: where it starts (the session needs the scene before the first build).
std::optional<RecordingStart> read_recording_start(const std::string& path);

}  // namespace fc

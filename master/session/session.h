#pragma once
// A running session (DESIGN.md, "Sessions change while they run"): the scene spec, the scene
// pipeline on a worker thread, the geometry cache, the clock, the input and the transport,
// and one next_frame() that `run`, the simulator and the benches loop over. Every setting of
// the scene is editable while it runs: an edit is a JSON merge patch (RFC 7386) on the spec,
// validated before it applies (refused with its JSON path otherwise, nothing changed).
// Render-only edits reach the renderers in the next frame as a new style version (no geometry
// is uploaded); geometry edits rerun only the stages downstream of the change, on the worker,
// while every channel keeps drawing the current scene, and the new version is drawn by every
// channel from the same frame on. Edits come from an edits file (--edits), the control port
// (--control) and edit(), and are recorded and played back with the input.
//
// Under MPI every rank makes a Session; only rank 0's builds, reads input and takes edits, the
// others receive what it sends.
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/display.h"
#include "config/scene_spec.h"
#include "core/desktop_input.h"
#include "core/frame_state.h"
#include "core/scene.h"
#include "core/scene_style.h"
#include "master/frame_clock.h"
#include "master/scene_pipeline.h"
#include "master/session/run_navigation.h"
#include "master/session/scene_builder.h"
#include "master/transport/frame_transport.h"

namespace fc {

class ControlPort;
struct ScriptedEdit;

struct SessionOptions {
  SceneSpec spec;
  std::string cache;             // geometry cache folder; "": the default, "none": off
  BackendOptions backend;        // where the stages run; its threads: the first build's (0: all cores)
  unsigned build_threads = 0;    // threads of rebuilds after edits (0: half the cores)
  std::optional<int> frames;     // frames to draw; default: until closed with windows, else one (or a playback's length)
  bool windows = false;          // on screen: real-time clock, runs until closed
  std::optional<double> timestep;  // seconds per frame (default: real time in windows, 1/60 headless)
  double period = 10.0;          // seconds per animation cycle
  RunInputOptions input;
  std::string edits;             // an edits file (master/session/edit_script.h)
  int control_port = -1;         // -1: none; 0: a free port
  std::string control_bind = "127.0.0.1";
  bool quiet = false;            // no progress bars
  // The first frame after a geometry edit may wait this share of the last frame's time (at
  // most 100 ms) for its rebuild, so a quick rebuild is drawn in that frame, not a frame later;
  // the frames drawn while a longer one runs do not wait.
  double rebuild_wait = 0.25;
  // Every frame waits for the rebuild in flight, so a geometry edit is drawn on the frame it
  // is applied, however long it builds: scripted captures and tests, not interactive use.
  bool wait_for_rebuilds = false;
};

// What the window layer saw this frame (read on the main thread).
struct SessionInput {
  bool close = false;  // a window was closed
  DesktopInput desktop;
  std::optional<HeadPose> head;        // the simulator's head (else the display's)
  std::optional<HeadPose> moved_head;  // the simulator's head, when it moved (recorded)
  std::optional<SimulatedWand> wand;   // the simulator's wand
  bool wand_on_console = false;        // the wand works the console's panel: it does not navigate
};

// The tracked (or simulated) wand of the last frame, in the room, with its raw buttons.
struct WandSample {
  HeadPose pose;
  std::uint32_t buttons = 0;  // numbered as the flystick's
  float joystick = 0.f;       // forward axis
};

struct SessionFrame {
  FrameState state;
  std::shared_ptr<const Scene> scene;
  std::shared_ptr<const SceneStyle> style;
  bool stop = false;
  bool new_scene = false, new_style = false;  // first drawn in this frame
};

struct EditOutcome {
  enum class Status { Applied, Refused };
  Status status = Status::Refused;
  bool changed = false;   // the spec differs from the one before
  bool rebuild = false;   // geometry: a new scene version follows when the worker has built it
  std::string path, error;  // why it was refused (the JSON path)
  std::uint64_t scene_version = 0, style_version = 0;  // drawn from the next frame
  // {"status": "applied" | "refused", "changed", "rebuild", "scene_version", "style_version",
  //  "path", "error"}: the control port's reply line.
  nlohmann::json to_json() const;
};

class Session {
 public:
  // The master builds the first scene (or loads it from the cache) and shares it; the other
  // ranks receive it. Throws what the stages, the edits file or the control port throw.
  Session(SessionOptions options, const Display& display, FrameTransport& transport);
  // Without a display (`flowcave render`, which has a camera of its own): no input or
  // navigation, the frame state's head and room at their defaults.
  Session(SessionOptions options, FrameTransport& transport);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // The next frame: the master applies the edits due, takes a finished rebuild, reads input,
  // and shares the frame state (and a new scene or style) with every rank.
  SessionFrame next_frame(const SessionInput& input = {});
  // The frame just returned has been swapped on every window here.
  void swapped();

  // Applies `patch` now (master only); the next frame shows it.
  EditOutcome edit(const nlohmann::json& patch);
  // The view's settings that are the display's, not the scene's, changed while it runs (master
  // only; recorded and played back like edits): {"eye_separation": metres (0: the display's),
  // "stereo": "display" | "mono" | "side_by_side" | "top_bottom" | "anaglyph" | "quad"
  // (a preview of the stereo mode in the same windows), "speed": navigation speed (> 0)}.
  // Every channel of every rank draws them from the next frame. Refused with the JSON path.
  EditOutcome set_view(const nlohmann::json& settings);
  float eye_separation() const;           // in use now (metres)
  // Records the session into `path` from the next frame on (master only; the console's View
  // panel): a recording of its own that starts with the scene drawn, the edits not yet built,
  // the view settings, the navigation and the held input, so `--playback` draws the same
  // frames from that frame on, whatever scene the command line names. Returns why it cannot
  // (already recording, no navigation, a file that cannot be written); empty when it will.
  std::string start_recording(const std::string& path);
  // Ends it with the last frame drawn; the file is complete (renamed into place) on return.
  void stop_recording();
  struct RecordingStatus {
    std::string path;
    std::uint64_t from_frame = 0;  // its first frame (a start pending: the next frame)
    std::size_t events = 0;
  };
  std::optional<RecordingStatus> recording() const;
  std::string stereo_mode_name() const;   // in use now

  bool is_master() const;
  const SceneSpec& spec() const { return spec_; }  // with every applied edit
  const SceneSpec& built_spec() const { return built_spec_; }  // what the scene drawn was built from
  // The per-line attributes of the traced lines, unfiltered (filter histograms); null when the
  // scene came from the cache and has not been rebuilt.
  std::shared_ptr<const std::vector<Attribute>> line_attributes() const { return line_attributes_; }
  // The newest progress of the rebuild in flight (stage, done of total), if one reported yet.
  std::optional<BuildProgress> build_progress() const;
  std::shared_ptr<const Scene> scene() const { return scene_; }
  std::shared_ptr<const SceneStyle> style() const { return style_; }
  const Bounds& bounds() const { return bounds_; }
  // Whether a geometry edit is still being built.
  bool rebuilding() const;
  // Waits for the rebuild in flight (benchmarks, tests); the next frame draws it.
  void wait_for_rebuild();
  ScenePipeline::Runs runs() const;  // stage runs of the builds finished so far
  ScenePipeline::StageTimes last_rebuild_times() const;  // of the last rebuild finished
  int control_port() const;  // 0 without one
  const std::vector<std::string>& messages() const { return messages_; }  // rebuild failures, said on stderr too
  // The master's input and navigation (latencies, the tracker's port); null elsewhere.
  RunNavigation* navigation() { return navigation_ ? &*navigation_ : nullptr; }
  void report() const;
  // The wand of the last frame (none when no wand is tracked or simulated).
  const std::optional<WandSample>& wand() const { return wand_; }

 private:
  void apply_due_edits(std::uint64_t frame);
  void reply_to_control_port();
  void take_rebuild(std::uint64_t frame, double time);
  void publish(std::shared_ptr<const Scene> scene, std::shared_ptr<const LineSet> lines, const SceneSpec& built);
  void restyle();
  void say(const std::string& message);
  void begin_recording(std::uint64_t frame, double time, float phase);
  nlohmann::json view_settings() const;  // set_view's form, complete
  Session(SessionOptions options, const Display* display, FrameTransport& transport);

  SessionOptions options_;
  const Display* display_;
  FrameTransport& transport_;
  FrameClock clock_;
  std::optional<RunNavigation> navigation_;
  std::unique_ptr<SceneBuilder> builder_;
  std::unique_ptr<ControlPort> control_;
  std::vector<ScriptedEdit> script_;
  std::size_t next_script_ = 0, next_played_ = 0, next_rebuilt_ = 0;  // cursors into the script and the played events

  SceneSpec spec_, built_spec_;  // the newest applied, and the one the current scene was built from
  StageKeys requested_keys_;     // of the newest spec the worker was asked to build
  std::uint64_t requests_ = 0, waited_for_ = 0;  // the newest request, and the one a frame last waited for
  std::shared_ptr<const Scene> scene_;
  std::shared_ptr<const SceneStyle> style_;
  std::uint64_t style_versions_ = 0;
  Bounds bounds_;
  bool new_scene_ = false, new_style_ = false;
  std::optional<std::uint64_t> frame_limit_;
  std::uint64_t frame_ = 0;
  DesktopInput last_desktop_;
  std::optional<std::chrono::steady_clock::time_point> last_frame_start_;
  double last_frame_seconds_ = 0.0;
  std::vector<std::string> messages_;
  StageKeys built_keys_;
  std::shared_ptr<const std::vector<Attribute>> line_attributes_;
  std::optional<BuildProgress> progress_;
  std::optional<WandSample> wand_;
  float eye_separation_ = 0.f;   // 0: the display's
  std::int32_t stereo_mode_ = -1;  // -1: the display's
  std::string pending_recording_;   // starts at the top of the next frame
  std::uint64_t recording_from_ = 0;
  std::uint64_t recorded_requests_from_ = 0;  // the requests made before the recording began
};

}  // namespace fc

#include "master/session/session.h"

#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>
#include <utility>

#include "config/config_error.h"
#include "master/built_scene.h"
#include "master/input/desktop_controls.h"
#include "master/io/input_error.h"
#include "master/session/control_port.h"
#include "master/session/edit_script.h"
#include "master/session/scene_builder.h"

namespace fc {

nlohmann::json EditOutcome::to_json() const {
  nlohmann::json j{{"status", status == Status::Applied ? "applied" : "refused"}, {"scene_version", scene_version}, {"style_version", style_version}};
  if (status == Status::Applied) {
    j["changed"] = changed;
    j["rebuild"] = rebuild;
  } else {
    j["path"] = path.empty() ? "/" : path;
    j["error"] = error;
  }
  return j;
}

Session::Session(SessionOptions options, FrameTransport& transport) : Session(std::move(options), nullptr, transport) {}

Session::Session(SessionOptions options, const Display& display, FrameTransport& transport) : Session(std::move(options), &display, transport) {}

Session::Session(SessionOptions options, const Display* display, FrameTransport& transport)
    : options_(std::move(options)),
      display_(display),
      transport_(transport),
      clock_(options_.timestep ? options_.timestep : (options_.windows ? std::nullopt : std::optional<double>(1.0 / 60.0)), options_.period) {
  if (!transport_.is_master()) {
    transport_.share_scene(scene_, style_);
    bounds_ = bounds_of(*scene_);
    return;
  }
  // A recording made mid-session plays back from where it started: its frame, time and scene.
  if (display_ && !options_.input.playback.empty()) {
    if (const std::optional<RecordingStart> start = read_recording_start(options_.input.playback)) {
      try {
        options_.spec = scene_spec_from_json(start->scene);
      } catch (const ConfigError& e) {
        throw InputError(options_.input.playback, "line 1: /start/scene" + e.path + ": " + e.message);
      }
      frame_ = start->frame;
      clock_.start_at(start->frame, start->time);
      std::fprintf(stderr, "flowcave: %s starts at frame %llu: playing back its scene, not the command line's\n", options_.input.playback.c_str(),
                   static_cast<unsigned long long>(frame_));
    }
  }
  spec_ = built_spec_ = options_.spec;
  if (spec_.implicit && spec_.implicit->inflow.empty())
    say("the scene's implicit flow volume has no inflow texture to show (\"implicit\": {\"inflow\": [...]}): only its stream and time surfaces are drawn");
  if (!options_.edits.empty()) script_ = read_edit_script(options_.edits);  // checked before the long first build
  const Backend backend = Backend::create(options_.backend);
  if (!options_.quiet) std::fprintf(stderr, "flowcave: backend %s\n", backend.note().c_str());
  BuiltScene built = build_scene(spec_, options_.cache, backend);
  scene_ = built.scene;
  style_ = std::make_shared<const SceneStyle>(scene_style(spec_, *scene_, ++style_versions_));
  bounds_ = built.bounds;
  transport_.share_scene(scene_, style_);
  requested_keys_ = built_keys_ = stage_keys(spec_);
  line_attributes_ = built.pipeline->traced_line_attributes();
  if (options_.control_port >= 0) {
    control_ = std::make_unique<ControlPort>(options_.control_bind, options_.control_port);
    std::fprintf(stderr, "flowcave: control port: listening on %s:%d (one JSON merge patch per line)\n", options_.control_bind.c_str(), control_->port());
  }
  if (options_.frames) frame_limit_ = frame_ + std::uint64_t(*options_.frames);
  else if (!options_.windows) frame_limit_ = frame_ + 1;
  // The demo turns once over a headless run (there is no real time to turn by).
  const double turns = options_.windows ? 0.0 : 1.0 / double(std::max<std::uint64_t>(frame_limit_.value_or(1), 1));
  // Framed by the data's domain, the view stays put while edits change what is drawn.
  if (display_) {
    navigation_.emplace(options_.input, *display_, framing_bounds(*scene_), turns);
    if (navigation_->playback_frames() && !options_.frames) frame_limit_ = *navigation_->playback_frames();
    navigation_->set_scene(scene_, spec_.render.focus.empty() ? built.pipeline->lines() : nullptr);
  }
  // Rebuilds share the machine with the renderers: by default they take half its cores, so
  // the frames drawn meanwhile stay near their usual time.
  const unsigned build_threads = options_.build_threads ? options_.build_threads : std::max(1u, std::thread::hardware_concurrency() / 2);
  const bool playback = navigation_ && !navigation_->played_session_events().empty();
  builder_ = std::make_unique<SceneBuilder>(built.pipeline, BackendOptions{options_.backend.choice, build_threads}, options_.quiet, playback);
}

Session::~Session() {
  if (pending_recording_.empty()) return;  // a recording in progress is ended by its navigation
  std::error_code ec;
  std::filesystem::remove(pending_recording_ + ".part", ec);
}

bool Session::is_master() const { return transport_.is_master(); }

void Session::say(const std::string& m) {
  std::fprintf(stderr, "flowcave: %s\n", m.c_str());
  messages_.push_back(m);
}

void Session::restyle() {
  style_ = std::make_shared<const SceneStyle>(scene_style(spec_, *scene_, ++style_versions_));
  new_style_ = true;
}

EditOutcome Session::edit(const nlohmann::json& patch) {
  if (!is_master()) throw std::logic_error("edits go to the master (rank 0)");
  EditOutcome out;
  out.scene_version = scene_->version;
  out.style_version = style_->version;
  SceneSpec next;
  StageKeys keys;
  std::shared_ptr<const SceneStyle> style;
  try {
    next = patched_spec(spec_, patch);
    keys = stage_keys(next);
    // Made before anything changes: an inflow image that cannot be read refuses the edit.
    style = std::make_shared<const SceneStyle>(scene_style(next, *scene_, style_versions_ + 1));
  } catch (const ConfigError& e) {
    out.path = e.path.empty() ? "/" : e.path;
    out.error = e.message;
    return out;
  } catch (const std::exception& e) {  // a file the spec names that cannot be stat'ed
    out.error = e.what();
    return out;
  }
  out.status = EditOutcome::Status::Applied;
  out.changed = next != spec_;
  if (!out.changed) return out;
  if (navigation_ && navigation_->recording()) navigation_->record(InputEvent{frame_, clock_.time(frame_), InputSource::Edit, patch.dump()});
  spec_ = std::move(next);
  if (keys != requested_keys_ && keys == built_keys_) {
    builder_->cancel();  // back to the geometry drawn (a console's cancel): nothing to build
    requested_keys_ = keys;
    progress_.reset();
  } else if (keys != requested_keys_) {
    requests_ = builder_->request(spec_);
    requested_keys_ = keys;
    out.rebuild = true;
  }
  style_ = std::move(style);  // the render settings show at once, on the current scene
  ++style_versions_;
  new_style_ = true;
  out.style_version = style_->version;
  return out;
}

EditOutcome Session::set_view(const nlohmann::json& j) {
  if (!is_master()) throw std::logic_error("view settings go to the master (rank 0)");
  EditOutcome out;
  out.scene_version = scene_->version;
  out.style_version = style_->version;
  auto refuse = [&](const std::string& path, const std::string& why) {
    out.path = path, out.error = why;
    return out;
  };
  if (!j.is_object()) return refuse("/", "view settings are an object: {\"eye_separation\", \"stereo\", \"speed\"}");
  float separation = eye_separation_, speed = navigation_ ? navigation_->speed() : 0.f;
  std::int32_t stereo = stereo_mode_;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string at = "/" + it.key();
    if (it.key() == "eye_separation") {
      if (!it->is_number() || !(it->get<double>() >= 0.0 && it->get<double>() <= 0.2)) return refuse(at, "must be a number of metres in [0, 0.2] (0: the display's)");
      separation = it->get<float>();
    } else if (it.key() == "stereo") {
      if (!it->is_string()) return refuse(at, "must be a stereo mode's name");
      const std::string name = it->get<std::string>();
      bool known = name == "display";
      if (known) stereo = -1;
      for (const auto& [mode, n] : kStereoModeNames)
        if (name == n) stereo = std::int32_t(mode), known = true;
      if (!known) return refuse(at, "must be \"display\", \"mono\", \"quad\", \"side_by_side\", \"top_bottom\" or \"anaglyph\"");
    } else if (it.key() == "speed") {
      if (!it->is_number() || !(it->get<double>() > 0.0 && it->get<double>() < 1e4)) return refuse(at, "must be a positive number (scene radii per second)");
      if (!navigation_) return refuse(at, "this session has no navigation");
      speed = it->get<float>();
    } else {
      return refuse(at, "unknown key (eye_separation, stereo, speed)");
    }
  }
  out.status = EditOutcome::Status::Applied;
  out.changed = separation != eye_separation_ || stereo != stereo_mode_ || (navigation_ && speed != navigation_->speed());
  if (!out.changed) return out;
  if (navigation_ && navigation_->recording()) navigation_->record(InputEvent{frame_, clock_.time(frame_), InputSource::View, j.dump()});
  eye_separation_ = separation;
  stereo_mode_ = stereo;
  if (navigation_) navigation_->set_speed(speed);
  return out;
}

nlohmann::json Session::view_settings() const {
  nlohmann::json j{{"eye_separation", eye_separation_}, {"stereo", stereo_mode_ < 0 ? std::string("display") : stereo_mode_name()}};
  if (navigation_) j["speed"] = navigation_->speed();
  return j;
}

std::string Session::start_recording(const std::string& path) {
  if (!is_master()) return "recordings are made by the master (rank 0)";
  if (!navigation_) return "this session has no navigation to record (flowcave render has a camera of its own)";
  if (const std::optional<RecordingStatus> r = recording()) return "already recording to " + r->path;
  if (path.empty()) return "no file named to record into";
  {  // said now, not a frame later: the file can be written (the recorder writes it next frame)
    std::error_code ec;
    if (const std::filesystem::path folder = std::filesystem::path(path).parent_path(); !folder.empty()) std::filesystem::create_directories(folder, ec);
    std::ofstream probe(path + ".part", std::ios::trunc);
    if (!probe) return path + ": cannot write the input recording";
  }
  pending_recording_ = path;
  return "";
}

void Session::begin_recording(std::uint64_t frame, double time, float phase) {
  RecordingStart start;
  start.frame = frame;
  start.time = time;
  start.scene = to_json(built_spec_);  // what is drawn; edits not built yet follow as an edit
  const std::string path = std::exchange(pending_recording_, std::string());
  try {
    navigation_->start_recording(path, start, phase);
  } catch (const std::exception& e) {
    say(std::string("record: ") + e.what());
    return;
  }
  recording_from_ = frame;
  // Rebuilds are recorded by their request's number from here: played back, the recording's
  // first request is number 1 (a rebuild in flight now is requested again by the edit below).
  recorded_requests_from_ = requests_ - (requested_keys_ != built_keys_ ? 1 : 0);
  if (spec_ != built_spec_) navigation_->record(InputEvent{frame, time, InputSource::Edit, spec_patch(built_spec_, spec_).dump()});
  navigation_->record(InputEvent{frame, time, InputSource::View, view_settings().dump()});
  say("recording to " + path + " from frame " + std::to_string(frame));
}

void Session::stop_recording() {
  if (!pending_recording_.empty()) {
    std::error_code ec;
    std::filesystem::remove(pending_recording_ + ".part", ec);
    pending_recording_.clear();
  }
  if (!navigation_ || !navigation_->recording()) return;
  const std::string path = navigation_->recording_path();
  const std::size_t events = navigation_->recorded_events();
  navigation_->stop_recording();
  say("recorded " + std::to_string(events) + " events to " + path + " (play it back with --playback " + path + ")");
}

std::optional<Session::RecordingStatus> Session::recording() const {
  if (!pending_recording_.empty()) return RecordingStatus{pending_recording_, frame_, 0};
  if (!navigation_ || !navigation_->recording()) return std::nullopt;
  return RecordingStatus{navigation_->recording_path(), recording_from_, navigation_->recorded_events()};
}

float Session::eye_separation() const { return eye_separation_ > 0.f ? eye_separation_ : (display_ ? display_->stereo.eye_separation : 0.f); }

std::string Session::stereo_mode_name() const {
  const StereoMode mode = stereo_mode_ >= 0 ? StereoMode(stereo_mode_) : (display_ ? display_->stereo.mode : StereoMode::Mono);
  return name_of(mode);
}

void Session::apply_due_edits(std::uint64_t frame) {
  if (navigation_) {  // edits of a recording played back, at their frames
    const std::vector<InputEvent>& played = navigation_->played_session_events();
    for (; next_played_ < played.size() && played[next_played_].frame <= frame; ++next_played_) {
      const InputEvent& e = played[next_played_];
      if (e.source != InputSource::Edit && e.source != InputSource::View) continue;
      const nlohmann::json patch = nlohmann::json::parse(e.data, nullptr, false);
      const EditOutcome o = patch.is_discarded() ? EditOutcome{} : e.source == InputSource::View ? set_view(patch) : edit(patch);
      if (o.status != EditOutcome::Status::Applied) say("playback: frame " + std::to_string(e.frame) + ": the recorded edit was refused: " + o.path + ": " + o.error);
    }
  }
  for (; next_script_ < script_.size() && script_[next_script_].frame <= frame; ++next_script_) {
    const ScriptedEdit& e = script_[next_script_];
    const EditOutcome o = edit(e.patch);
    if (o.status != EditOutcome::Status::Applied) say(options_.edits + ":" + std::to_string(e.line) + ": edit refused: " + o.path + ": " + o.error);
  }
  reply_to_control_port();
  for (const BuildProgress& p : builder_->take_progress()) {
    if (p.request == requests_) progress_ = p;
    if (control_) control_->broadcast(nlohmann::json{{"event", "progress"}, {"stage", p.stage}, {"done", p.done}, {"total", p.total}}.dump());
  }
}

void Session::reply_to_control_port() {
  if (!control_) return;
  for (const ControlPort::Line& line : control_->poll()) {
    const nlohmann::json patch = nlohmann::json::parse(line.text, nullptr, false);
    if (patch.is_discarded()) {
      control_->reply(line.client, nlohmann::json{{"status", "error"}, {"error", "not a JSON line: one merge patch per line, e.g. {\"render\": {\"colormap\": \"magma\"}}"}}.dump());
      continue;
    }
    control_->reply(line.client, edit(patch).to_json().dump());
  }
}

std::optional<BuildProgress> Session::build_progress() const { return progress_; }

void Session::publish(std::shared_ptr<const Scene> scene, std::shared_ptr<const LineSet> lines, const SceneSpec& built) {
  const bool changed = scene->version != scene_->version;
  scene_ = std::move(scene);
  built_spec_ = built;
  built_keys_ = stage_keys(built);
  bounds_ = bounds_of(*scene_);
  progress_.reset();
  new_scene_ = new_scene_ || changed;
  if (navigation_) navigation_->set_scene(scene_, built.render.focus.empty() ? std::move(lines) : nullptr);
  restyle();
}

void Session::take_rebuild(std::uint64_t frame, double time) {
  if (!builder_) return;
  // Played back, a rebuilt scene is drawn on the frame it was drawn when recorded, however
  // long the build takes now; live, as soon as it is ready.
  std::optional<SceneBuilder::Result> r;
  if (navigation_ && !navigation_->played_session_events().empty()) {
    const std::vector<InputEvent>& played = navigation_->played_session_events();
    std::optional<std::uint64_t> due;  // the recorded request (0: one made before the recording)
    for (; next_rebuilt_ < played.size() && played[next_rebuilt_].frame <= frame; ++next_rebuilt_)
      if (played[next_rebuilt_].source == InputSource::Rebuilt && played[next_rebuilt_].frame == frame)
        due = std::strtoull(played[next_rebuilt_].data.c_str(), nullptr, 10);
    if (!due) return;
    if (*due > 0) r = builder_->take(*due);
    if (!r) {  // not a request of this playback: the newest build
      builder_->wait_idle();
      r = builder_->take();
    }
  } else if (options_.wait_for_rebuilds) {
    builder_->wait_idle();
  } else if (options_.rebuild_wait > 0.0 && waited_for_ != requests_ && builder_->busy()) {
    // Once per request: a rebuild that is not done by then is a long one, and the frames
    // drawn while it runs do not wait for it.
    waited_for_ = requests_;
    builder_->wait_idle_for(std::min(0.1, options_.rebuild_wait * last_frame_seconds_));
  }
  if (!r) r = builder_->take();
  if (!r) return;
  if (!r->scene) {
    say("the edited scene could not be built (" + r->error + "); it stays as it was");
    spec_ = built_spec_;
    requested_keys_ = stage_keys(spec_);
    progress_.reset();
    restyle();
    if (control_) control_->broadcast(nlohmann::json{{"event", "rebuild_failed"}, {"error", r->error}}.dump());
    return;
  }
  if (r->line_attributes) line_attributes_ = r->line_attributes;
  publish(r->scene, r->lines, r->spec);
  if (navigation_ && navigation_->recording()) navigation_->record(InputEvent{frame, time, InputSource::Rebuilt,
                                                                        std::to_string(r->request > recorded_requests_from_ ? r->request - recorded_requests_from_ : 0)});
  if (control_) control_->broadcast(nlohmann::json{{"event", "scene"}, {"scene_version", scene_->version}, {"frame", frame}}.dump());
}

SessionFrame Session::next_frame(const SessionInput& in) {
  FrameMessage m;
  if (is_master()) {
    const auto now = std::chrono::steady_clock::now();
    if (last_frame_start_) last_frame_seconds_ = std::chrono::duration<double>(now - *last_frame_start_).count();
    last_frame_start_ = now;
    const std::uint64_t frame = frame_;
    FrameState& f = m.state;
    f.frame = frame;
    f.time = clock_.time(frame);
    f.phase = clock_.phase(f.time);
    m.stop = in.close || (frame_limit_ && frame >= *frame_limit_);
    if (!m.stop) {
      if (!pending_recording_.empty()) begin_recording(frame, f.time, f.phase);
      apply_due_edits(frame);
      take_rebuild(frame, f.time);
    }
    if (navigation_ && !m.stop) {  // the frame that stops is not drawn: not input's either
      const RunNavigation::Frame n = navigation_->frame(frame, f.time, f.phase, in.head.value_or(display_->head), desktop_axes(in.desktop, last_desktop_),
                                                        in.wand, in.moved_head, in.wand_on_console);
      f.head_position = n.head.position;
      f.head_orientation = n.head.orientation;
      f.room_from_world = n.room_from_world;
      if (n.wand) f.wand_visible = 1, f.wand_position = n.wand->position, f.wand_orientation = n.wand->orientation;
      wand_.reset();
      if (n.wand) wand_ = WandSample{*n.wand, n.wand_buttons, n.wand_joystick};
    }
    last_desktop_ = in.desktop;
    f.scene_version = scene_->version;
    f.style_version = style_->version;
    f.eye_separation = eye_separation_;
    f.stereo_mode = stereo_mode_;
    m.new_scene = new_scene_;
    m.new_style = new_style_;
    new_scene_ = new_style_ = false;
  }
  transport_.share_frame(m, scene_, style_);
  SessionFrame out;
  out.stop = m.stop != 0;
  out.state = m.state;
  out.scene = scene_;
  out.style = style_;
  out.new_scene = m.new_scene != 0;
  out.new_style = m.new_style != 0;
  if (out.stop) return out;
  if (!is_master() && m.new_scene) bounds_ = bounds_of(*scene_);
  if (scene_->version != m.state.scene_version || style_->version != m.state.style_version) {
    throw std::runtime_error("frame " + std::to_string(m.state.frame) + " names scene version " + std::to_string(m.state.scene_version) + " and style " +
                             std::to_string(m.state.style_version) + ", this rank has " + std::to_string(scene_->version) + " and " +
                             std::to_string(style_->version));
  }
  ++frame_;
  return out;
}

void Session::swapped() {
  if (navigation_) navigation_->swapped();
}

bool Session::rebuilding() const { return builder_ && builder_->busy(); }

void Session::wait_for_rebuild() {
  if (builder_) builder_->wait_idle();
}

ScenePipeline::Runs Session::runs() const { return builder_ ? builder_->runs() : ScenePipeline::Runs{}; }

ScenePipeline::StageTimes Session::last_rebuild_times() const { return builder_ ? builder_->last_times() : ScenePipeline::StageTimes{}; }

int Session::control_port() const { return control_ ? control_->port() : 0; }

void Session::report() const {
  if (navigation_) navigation_->report();
}

}  // namespace fc

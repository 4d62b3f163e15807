#include "master/session/run_navigation.h"

#include <algorithm>
#include <cstdio>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "master/input/desktop_controls.h"
#include "master/input/line_picking.h"

namespace fc {

std::pair<double, double> median_and_p99(std::vector<double> s) {
  if (s.empty()) return {0.0, 0.0};
  std::sort(s.begin(), s.end());
  return {s[s.size() / 2], s[std::min(s.size() - 1, std::size_t(double(s.size()) * 0.99))]};
}

RunNavigation::RunNavigation(const RunInputOptions& o, const Display& display, const Bounds& bounds, double turns_per_frame)
    : turns_per_frame_(turns_per_frame), screens_(display.screens), stereo_(display.stereo), head_outside_(display.screens.size(), false) {
  home_ = fit_scene_to_room(bounds, display);
  const glm::vec3 centre = bounds.empty ? glm::vec3(0.f) : bounds.center();
  pivot_ = glm::vec3(home_ * glm::vec4(centre, 1.f));
  centre_ = centre;
  scene_radius_ = bounds.empty ? 1.f : bounds.radius();
  InputConfig config = display.input;
  if (!o.navigation.empty()) config.navigation = parse_navigation_mode(o.navigation, "--navigation");
  auto log = [](const std::string& m) { std::fprintf(stderr, "flowcave: %s\n", m.c_str()); };
  std::optional<NavigationState> start;
  if (!o.playback.empty()) {
    InputRecording r = read_input_recording(o.playback);
    if (r.start) start = r.start->navigation, last_time_ = r.start->previous_time;
    for (const InputEvent& e : r.events)
      if (e.source == InputSource::Edit || e.source == InputSource::Rebuilt || e.source == InputSource::View) session_events_.push_back(e);
      else if (e.source == InputSource::Console) console_events_.push_back(e);
    std::fprintf(stderr, "flowcave: playing back %zu input events over %llu frames from %s\n", r.events.size(),
                 static_cast<unsigned long long>(r.last_frame() + 1), o.playback.c_str());
    session_ = std::make_unique<InputSession>(config, std::move(r), log);
  } else if (!o.record.empty() || (!o.no_devices && (config.spacemouse || config.gamepad || config.dtrack || config.navigation))) {
    if (o.no_devices) config.spacemouse.reset(), config.gamepad.reset(), config.dtrack.reset();
    std::unique_ptr<HidBackend> hid;
    if (config.spacemouse || config.gamepad) {
      try {
        hid = make_hidapi_backend();
      } catch (const std::exception& e) {
        log(std::string(e.what()) + "; going on without HID devices");
      }
    }
    session_ = std::make_unique<InputSession>(config, std::move(hid), log, o.tracker_port);
  }
  if (session_) {
    if (!o.record.empty()) {
      recorder_ = std::make_unique<InputRecorder>(o.record);
      recording_path_ = o.record;
      session_->record_to(recorder_.get());
    }
    const float radius = bounds.empty ? 1.f : bounds.radius() * glm::length(glm::vec3(home_[0]));
    navigation_.emplace(home_, centre, radius, config.mode(), config.speed);
    if (start) navigation_.emplace(*start);  // a recording made mid-session: where it started
    log(std::string("navigation: ") + navigation_mode_name(navigation_->mode()));
  }
  config_ = config;
}

RunNavigation::~RunNavigation() { stop_recording(); }

void RunNavigation::start_recording(const std::string& path, RecordingStart start, float phase) {
  if (recorder_) throw std::runtime_error(path + ": already recording to " + recording_path_);
  if (!session_) take_over(demo_room_from_world(start.frame, phase), start.time);
  start.navigation = navigation_->state();
  start.previous_time = last_time_;
  const std::uint64_t frame = start.frame;
  const double time = start.time;
  recorder_ = std::make_unique<InputRecorder>(path, start);
  recording_path_ = path;
  for (const InputEvent& e : session_->held_input(frame, time)) recorder_->record(e);
  if (on_console_) recorder_->record(InputEvent{frame, time, InputSource::Console, "1"});
  session_->record_to(recorder_.get());
}

void RunNavigation::stop_recording() {
  if (!recorder_) return;
  recorder_->record(InputEvent{last_frame_, last_frame_time_, InputSource::End, ""});
  if (session_) session_->record_to(nullptr);
  recorder_.reset();  // renamed into place
}

std::size_t RunNavigation::recorded_events() const { return recorder_ ? recorder_->events() : 0; }

glm::mat4 RunNavigation::demo_room_from_world(std::uint64_t frame, float phase) const {
  const float turn = 2.f * std::numbers::pi_v<float> * float(turns_per_frame_ > 0.0 ? double(frame) * turns_per_frame_ : double(phase));
  return glm::translate(glm::mat4(1.f), pivot_) * glm::rotate(glm::mat4(1.f), turn, glm::vec3(0, 1, 0)) * glm::translate(glm::mat4(1.f), -pivot_) * home_;
}

void RunNavigation::take_over(const glm::mat4& room_from_world, double time) {
  session_ = std::make_unique<InputSession>(config_, nullptr, [](const std::string& m) { std::fprintf(stderr, "flowcave: %s\n", m.c_str()); });
  navigation_.emplace(room_from_world, centre_, scene_radius_ * glm::length(glm::vec3(home_[0])), config_.mode(), config_.speed);
  last_time_ = time;
}

std::optional<std::uint64_t> RunNavigation::playback_frames() const {
  if (!session_ || !session_->playing_back()) return std::nullopt;
  return session_->recording_frames();
}

RunNavigation::Frame RunNavigation::frame(std::uint64_t frame, double time, float phase, const HeadPose& head, const SixAxis& keys,
                                          const std::optional<SimulatedWand>& wand, const std::optional<HeadPose>& moved_head, bool wand_on_console) {
  Frame out = frame_of_input(frame, time, phase, head, keys, wand, moved_head, wand_on_console);
  last_frame_ = frame, last_frame_time_ = time;
  check_head_inside(out.head);
  return out;
}

void RunNavigation::check_head_inside(const HeadPose& head) {
  for (std::size_t i = 0; i < screens_.size(); ++i) {
    float nearest = eye_distance(screens_[i], head.position);
    if (stereo_.mode != StereoMode::Mono) {
      for (Eye e : {Eye::Left, Eye::Right}) nearest = std::min(nearest, eye_distance(screens_[i], eye_position(head, e, stereo_.eye_separation)));
    }
    const bool outside = !(nearest >= kMinEyeDistance);
    if (outside && !head_outside_[i]) {  // said once per screen: people walk in and out
      head_outside_[i] = true;
      std::fprintf(stderr, "flowcave: the head is %s screen '%s' (%.3f m in front of it): its channels see from %.0f cm in front of it while it is there (said once)\n",
                   nearest < 0.f ? "behind" : "on", screens_[i].name.c_str(), double(nearest), double(kMinEyeDistance * 100.f));
    }
  }
}

RunNavigation::Frame RunNavigation::frame_of_input(std::uint64_t frame, double time, float phase, const HeadPose& head, const SixAxis& keys,
                                                   const std::optional<SimulatedWand>& wand, const std::optional<HeadPose>& moved_head,
                                                   bool wand_on_console) {
  Frame out;
  out.head = head;
  if (!session_) {  // the demo: the scene turning about the vertical through its centre
    out.room_from_world = demo_room_from_world(frame, phase);
    if (keys == SixAxis{} && !wand && !moved_head) return out;
    take_over(out.room_from_world, time);  // the desktop's keys or mouse, where the demo stands
  }
  InputFrame in = session_->poll(frame, time, keys, wand, moved_head);
  // Whether the wand works the console's panel is recorded, and played back from the recording.
  if (session_->playing_back()) {
    for (; next_console_ < console_events_.size() && console_events_[next_console_].frame <= frame; ++next_console_)
      on_console_ = console_events_[next_console_].data == "1";
    wand_on_console = on_console_;
  } else if (wand_on_console != on_console_) {
    on_console_ = wand_on_console;
    record(InputEvent{frame, time, InputSource::Console, on_console_ ? "1" : "0"});
  }
  if (in.head) out.head = *in.head;
  out.wand = in.navigation.wand;
  out.wand_buttons = in.flystick_buttons;
  out.wand_joystick = in.joystick_forward;
  if (wand_on_console) in.navigation.grab = in.navigation.pick = false, in.navigation.wand_turn = in.navigation.wand_forward = 0.f;
  in.navigation.head = out.head;
  in.navigation.dt = frame == 0 ? 0.0 : std::max(0.0, time - last_time_);
  last_time_ = time;
  navigation_->update(in.navigation);
  out.room_from_world = navigation_->room_from_world();
  if (in.navigation.pick && scene_) {
    if (!in.navigation.wand) {
      std::printf("pick: no wand is tracked\n");
    } else {
      const glm::mat4 world_from_room = glm::inverse(out.room_from_world);
      const glm::vec3 origin = glm::vec3(world_from_room * glm::vec4(in.navigation.wand->position, 1.f));
      const glm::vec3 ahead = glm::vec3(world_from_room * glm::vec4(in.navigation.wand->position + in.navigation.wand->orientation * glm::vec3(0, 0, -1), 1.f));
      if (const std::optional<LinePick> p = pick_nearest_line(*scene_, origin, ahead - origin, 0.1f * scene_radius_)) std::printf("%s\n", describe_pick(*p, lines_.get()).c_str());
      else std::printf("pick: no line within %.3g of the wand ray\n", double(0.1f * scene_radius_));
    }
    std::fflush(stdout);
  }
  if (in.tracker_latency) latencies_.tracker.push_back(*in.tracker_latency);
  pending_arrival_ = in.packet_arrival;
  return out;
}

void RunNavigation::set_speed(float speed) {
  config_.speed = speed;
  if (navigation_) navigation_->set_speed(speed);
}

float RunNavigation::speed() const { return navigation_ ? navigation_->speed() : config_.speed; }

std::string RunNavigation::mode_name() const {
  if (!navigation_) return std::string(navigation_mode_name(config_.mode())) + " (the demo turns until input comes)";
  return navigation_mode_name(navigation_->mode());
}

void RunNavigation::record(const InputEvent& event) {
  if (recorder_) recorder_->record(event);
}

void RunNavigation::swapped() {
  if (!pending_arrival_) return;
  latencies_.packet_to_swap.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - *pending_arrival_).count());
  pending_arrival_.reset();
}

void RunNavigation::report() const {
  if (!session_) return;
  const InputStats& s = session_->stats();
  std::fprintf(stderr, "flowcave: input: %zu tracker packets (%zu dropped), %zu HID reports (%zu dropped)", s.tracker_packets, s.tracker_dropped,
               s.hid_reports, s.hid_dropped);
  if (recorder_) std::fprintf(stderr, ", %zu events recorded", recorder_->events());
  if (!latencies_.packet_to_swap.empty()) {
    const auto [t50, t99] = median_and_p99(latencies_.tracker);
    const auto [s50, s99] = median_and_p99(latencies_.packet_to_swap);
    std::fprintf(stderr, "; latency: DTrack %.1f ms (p99 %.1f), packet to swap %.1f ms (p99 %.1f)", t50 * 1e3, t99 * 1e3, s50 * 1e3, s99 * 1e3);
  }
  std::fprintf(stderr, "\n");
}

}  // namespace fc

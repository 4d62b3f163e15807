#include "master/input/input_session.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace fc {

namespace {
std::uint32_t bit(InputAction a) { return 1u << unsigned(a); }

std::string pose_text(const HeadPose& p) {
  std::ostringstream text;
  text.precision(9);  // a float's digits: playback reads back the same pose
  text << p.position.x << " " << p.position.y << " " << p.position.z << " " << p.orientation.w << " " << p.orientation.x << " " << p.orientation.y << " "
       << p.orientation.z;
  return text.str();
}

// "x y z qw qx qy qz" at the start of `in`; false when it is not a pose.
bool read_pose(std::istringstream& in, HeadPose& p) {
  in >> p.position.x >> p.position.y >> p.position.z >> p.orientation.w >> p.orientation.x >> p.orientation.y >> p.orientation.z;
  if (!in || !(glm::length(p.orientation) > 0.5f)) return false;
  p.orientation = glm::normalize(p.orientation);
  return true;
}
}  // namespace

InputSession::InputSession(const InputConfig& config, std::unique_ptr<HidBackend> hid, Log log, std::optional<int> tracker_port)
    : config_(config), log_(std::move(log)), hid_(std::move(hid)) {
  if (hid_ && config_.spacemouse) {
    HidMatch m;
    m.kind = "SpaceMouse";
    m.vendors = config_.spacemouse->vendor ? std::vector<std::uint16_t>{config_.spacemouse->vendor} : std::vector<std::uint16_t>{0x046d, 0x256f};
    m.product = config_.spacemouse->product;
    m.serial = config_.spacemouse->serial;
    spacemouse_device_ = std::make_unique<HotplugDevice>(*hid_, m, log_);
  }
  if (hid_ && config_.gamepad) {
    HidMatch m;
    m.kind = "gamepad";
    m.vendors = {config_.gamepad->vendor};
    m.product = config_.gamepad->product;
    m.serial = config_.gamepad->serial;
    gamepad_device_ = std::make_unique<HotplugDevice>(*hid_, m, log_);
  }
  if (config_.dtrack) {
    udp_ = std::make_unique<UdpReceiver>(tracker_port.value_or(config_.dtrack->port));
    log_("DTrack: listening on UDP port " + std::to_string(udp_->port()));
  }
}

InputSession::InputSession(const InputConfig& config, InputRecording recording, Log log)
    : config_(config), log_(std::move(log)), recording_(std::move(recording)) {}

InputSession::~InputSession() = default;

void InputSession::drop(const std::string& why, bool tracker) {
  (tracker ? stats_.tracker_dropped : stats_.hid_dropped)++;
  const std::size_t n = tracker ? stats_.tracker_dropped : stats_.hid_dropped;
  stats_.last_drop = why;
  if (n <= 3 || (n & (n - 1)) == 0) log_(std::string(tracker ? "DTrack" : "HID") + ": dropped a bad " + (tracker ? "packet" : "report") + " (" + std::to_string(n) + " so far): " + why);
}

void InputSession::apply(const InputEvent& e, std::optional<std::chrono::steady_clock::time_point> arrival) {
  // The session's own events (edits, rebuilt scenes, view settings, the end) are recorded by
  // the session as it applies them, so a playback recorded again has each once.
  const bool session_event = e.source == InputSource::Edit || e.source == InputSource::Rebuilt || e.source == InputSource::View || e.source == InputSource::Console ||
                             e.source == InputSource::End;
  if (recorder_ && !session_event) recorder_->record(e);
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(e.data.data());
  switch (e.source) {
    case InputSource::SpaceMouse:
      ++stats_.hid_reports;
      try {
        apply_spacemouse_report({bytes, e.data.size()}, spacemouse_);
      } catch (const HidReportError& x) {
        drop(x.what(), false);
      }
      break;
    case InputSource::Gamepad:
      ++stats_.hid_reports;
      if (!config_.gamepad) break;
      try {
        gamepad_ = parse_gamepad_report({bytes, e.data.size()}, *config_.gamepad);
      } catch (const HidReportError& x) {
        drop(x.what(), false);
      }
      break;
    case InputSource::Keys: {
      std::istringstream in(e.data);
      SixAxis k;
      for (float& a : k.axes) in >> a;
      in >> k.buttons;
      if (!in) drop("keys: '" + e.data + "' is not six axes and a button mask", false);
      else keys_ = k;
      break;
    }
    case InputSource::Wand: {
      std::istringstream in(e.data);
      HeadPose p;
      std::uint32_t buttons = 0;
      if (!read_pose(in, p) || !(in >> buttons)) {
        drop("wand: '" + e.data + "' is not a position, a quaternion and buttons", false);
      } else {
        wand_ = p;
        flystick_buttons_ = buttons;
      }
      break;
    }
    case InputSource::Edit:
    case InputSource::Rebuilt:
    case InputSource::View:
    case InputSource::Console:
    case InputSource::End:
      break;  // the session's, not input (master/session/session.h)
    case InputSource::Head: {
      std::istringstream in(e.data);
      HeadPose p;
      if (!read_pose(in, p)) drop("head: '" + e.data + "' is not a position and a quaternion", false);
      else head_ = p;
      break;
    }
    case InputSource::DTrack: {
      ++stats_.tracker_packets;
      if (!config_.dtrack) break;
      try {
        const DTrackFrame f = parse_dtrack_packet(e.data);
        const DTrackConfig& d = *config_.dtrack;
        if (const TrackedPose* h = f.body(d.head_body); h && h->quality >= 0.f) head_ = room_pose(*h, d.calibration);
        if (const Flystick* s = f.flystick(d.wand_flystick)) {
          if (s->pose.quality >= 0.f) wand_ = room_pose(s->pose, d.calibration);
          flystick_buttons_ = s->buttons;  // buttons and joystick count even while untracked
          joystick_ = s->joystick;
        } else if (const TrackedPose* w = f.body(d.wand_body); w && w->quality >= 0.f) {
          wand_ = room_pose(*w, d.calibration);
        }
        latency_ = f.latency;
        last_tracker_time_ = e.time;
        if (arrival) arrival_ = arrival;
        if (said_silent_) log_("DTrack: receiving again");
        said_silent_ = false;
      } catch (const DTrackError& x) {
        drop(x.what(), true);
      }
      break;
    }
  }
}

std::vector<InputEvent> InputSession::held_input(std::uint64_t frame, double time) const {
  std::vector<InputEvent> events;
  if (head_) events.push_back({frame, time, InputSource::Head, pose_text(*head_)});
  if (wand_) events.push_back({frame, time, InputSource::Wand, pose_text(*wand_) + " 0"});
  if (keys_.axes != SixAxis{}.axes) {
    std::ostringstream text;
    text.precision(9);
    for (float a : keys_.axes) text << a << " ";
    text << 0;
    events.push_back({frame, time, InputSource::Keys, text.str()});
  }
  return events;
}

InputFrame InputSession::poll(std::uint64_t frame, double time, const SixAxis& keys, const std::optional<SimulatedWand>& wand,
                              const std::optional<HeadPose>& head) {
  if (recording_) {
    const std::vector<InputEvent>& events = recording_->events;
    for (; next_event_ < events.size() && events[next_event_].frame <= frame; ++next_event_) apply(events[next_event_], std::nullopt);
  } else {
    const auto now = std::chrono::steady_clock::now();
    if (keys != last_keys_) {  // the desktop's keys are recorded when they change
      std::ostringstream text;
      for (float a : keys.axes) text << a << " ";
      text << keys.buttons;
      apply(InputEvent{frame, time, InputSource::Keys, text.str()}, std::nullopt);
      last_keys_ = keys;
    }
    if (wand && wand != last_wand_) {
      apply(InputEvent{frame, time, InputSource::Wand, pose_text(wand->pose) + " " + std::to_string(wand->buttons)}, std::nullopt);
      last_wand_ = wand;
    }
    if (head) apply(InputEvent{frame, time, InputSource::Head, pose_text(*head)}, std::nullopt);
    auto hid_event = [&](InputSource s) {
      return [this, s, frame, time](const std::uint8_t* data, std::size_t n) {
        apply(InputEvent{frame, time, s, std::string(reinterpret_cast<const char*>(data), n)}, std::nullopt);
      };
    };
    if (spacemouse_device_) spacemouse_device_->poll(now, hid_event(InputSource::SpaceMouse));
    if (gamepad_device_) gamepad_device_->poll(now, hid_event(InputSource::Gamepad));
    if (udp_)
      while (std::optional<UdpReceiver::Datagram> packet = udp_->receive()) {
        if (packet->data.size() > kMaxDTrackPacket) {  // never parsed, never recorded
          ++stats_.tracker_packets;
          drop("packet over " + std::to_string(kMaxDTrackPacket) + " bytes", true);
          continue;
        }
        apply(InputEvent{frame, time, InputSource::DTrack, std::move(packet->data)}, packet->arrival);
      }
    if (recorder_) recorder_->end_frame();
  }
  if (config_.dtrack && last_tracker_time_ && time - *last_tracker_time_ > double(config_.dtrack->timeout) && !said_silent_) {
    log_("DTrack: no packet for " + std::to_string(time - *last_tracker_time_).substr(0, 4) + " s; holding the last head and wand pose");
    said_silent_ = true;
  }

  InputFrame out;
  NavigationInput& n = out.navigation;
  const SixAxis mouse = config_.spacemouse ? spacemouse_axes(spacemouse_, *config_.spacemouse) : SixAxis{};
  for (std::size_t a = 0; a < 6; ++a) n.axes[a] = std::clamp(mouse.axes[a] + gamepad_.axes[a] + keys_.axes[a], -1.f, 1.f);
  // Actions held now, from every source's buttons.
  std::uint32_t held = 0;
  if (config_.spacemouse)
    for (const auto& [index, action] : config_.spacemouse->buttons)
      if (mouse.buttons >> index & 1u) held |= bit(action);
  if (config_.gamepad)
    for (std::size_t b = 0; b < config_.gamepad->buttons.size(); ++b)
      if (gamepad_.buttons >> b & 1u) held |= bit(config_.gamepad->buttons[b].action);
  {  // the flystick's buttons, or the simulated wand's, numbered the same
    const DTrackConfig d = config_.dtrack.value_or(DTrackConfig{});
    if (flystick_buttons_ >> d.grab_button & 1u) held |= bit(InputAction::Grab);
    if (flystick_buttons_ >> d.reset_button & 1u) held |= bit(InputAction::Reset);
    if (flystick_buttons_ >> d.pick_button & 1u) held |= bit(InputAction::Pick);
  }
  held |= keys_.buttons & (bit(InputAction::Grab) | bit(InputAction::Reset) | bit(InputAction::NextMode) | bit(InputAction::Pick));
  const std::uint32_t pressed = held & ~held_before_;
  held_before_ = held;
  n.grab = held & bit(InputAction::Grab);
  n.reset = pressed & bit(InputAction::Reset);
  n.next_mode = pressed & bit(InputAction::NextMode);
  n.pick = pressed & bit(InputAction::Pick);
  n.wand = wand_;
  if (joystick_.size() >= 2) n.wand_turn = joystick_[0], n.wand_forward = joystick_[1];
  out.flystick_buttons = flystick_buttons_;
  out.joystick_forward = joystick_.size() >= 2 ? joystick_[1] : 0.f;
  if (head_) n.head = *head_;
  out.head = head_;
  out.tracker_latency = latency_;
  out.packet_arrival = arrival_;
  arrival_.reset();
  return out;
}

}  // namespace fc

// Input at the edge: SpaceMouse (both report layouts) and gamepad reports, DTrack packets over
// loopback UDP with calibration and every malformed case dropped and counted, hot-plugging
// through the hidapi test double, navigation modes, and record / playback giving the same
// navigation matrices bit for bit.
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "config/config_error.h"
#include "config/input_config.h"
#include "master/input/desktop_controls.h"
#include "master/input/dtrack.h"
#include "master/input/hid_devices.h"
#include "master/input/hid_reports.h"
#include "master/input/input_recording.h"
#include "master/input/input_session.h"
#include "master/input/line_picking.h"
#include "master/input/navigation.h"
#include "master/io/input_error.h"
#include "tests/test_paths.h"

namespace fc {
namespace {

std::vector<std::uint8_t> report(std::uint8_t id, std::initializer_list<int> values16) {
  std::vector<std::uint8_t> r{id};
  for (int v : values16) r.push_back(std::uint8_t(v & 0xff)), r.push_back(std::uint8_t((v >> 8) & 0xff));
  return r;
}

TEST(SpaceMouse, BothReportLayoutsAndButtons) {
  SpaceMouseConfig k;
  k.dead_zone = 0.f;
  SpaceMouseCounts c;
  // Older devices: translation and rotation in reports 1 and 2.
  EXPECT_EQ(apply_spacemouse_report(report(1, {350, -175, 70}), c), SpaceMouseReport::Translation);
  EXPECT_EQ(apply_spacemouse_report(report(2, {0, 35, -350}), c), SpaceMouseReport::Rotation);
  SixAxis s = spacemouse_axes(c, k);
  // Device x right stays right; device z (down) is -y; device y (towards the user) is +z.
  EXPECT_FLOAT_EQ(s.axes[0], 1.f);
  EXPECT_FLOAT_EQ(s.axes[1], -0.2f);
  EXPECT_FLOAT_EQ(s.axes[2], -0.5f);
  EXPECT_FLOAT_EQ(s.axes[3], 0.f);
  EXPECT_FLOAT_EQ(s.axes[4], 1.f);
  EXPECT_FLOAT_EQ(s.axes[5], 0.1f);
  // Newer devices: one 13-byte report with both.
  SpaceMouseCounts d;
  EXPECT_EQ(apply_spacemouse_report(report(1, {350, -175, 70, 0, 35, -350}), d), SpaceMouseReport::TranslationAndRotation);
  EXPECT_EQ(spacemouse_axes(d, k), s);
  // Buttons: a little-endian mask.
  EXPECT_EQ(apply_spacemouse_report(std::vector<std::uint8_t>{3, 0x05, 0x01}, d), SpaceMouseReport::Buttons);
  EXPECT_EQ(d.buttons, 0x105u);
  EXPECT_EQ(apply_spacemouse_report(std::vector<std::uint8_t>{0x17, 80}, d), SpaceMouseReport::Ignored);  // battery
  EXPECT_THROW(apply_spacemouse_report(std::vector<std::uint8_t>{1, 2, 3}, d), HidReportError);
  EXPECT_THROW(apply_spacemouse_report({}, d), HidReportError);
  // Dead zone, sensitivity, inversion.
  k.dead_zone = 0.1f;
  k.invert[0] = true;
  k.translation_sensitivity = {0.5f, 1.f, 1.f};
  SpaceMouseCounts e;
  apply_spacemouse_report(report(1, {175, 20, 0, 0, 0, 0}), e);
  const SixAxis t = spacemouse_axes(e, k);
  EXPECT_NEAR(t.axes[0], -0.5f * (0.5f - 0.1f) / 0.9f, 1e-6f);
  EXPECT_EQ(t.axes[2], 0.f);  // 20 / 350 is inside the dead zone
}

TEST(Gamepad, AxesAndButtonsWhereTheMapSays) {
  GamepadConfig g;
  g.report_size = 6;
  g.dead_zone = 0.f;
  g.axes = {{1, 8, false, 0.f, 255.f, 0}, {2, 16, true, -32768.f, 32767.f, 4}};
  g.buttons = {{5, 0, InputAction::Grab}, {5, 3, InputAction::Reset}};
  const std::vector<std::uint8_t> r{0, 255, 0x00, 0x80, 0, 0x08};
  const SixAxis s = parse_gamepad_report(r, g);
  EXPECT_FLOAT_EQ(s.axes[0], 1.f);
  EXPECT_FLOAT_EQ(s.axes[4], -1.f);
  EXPECT_EQ(s.buttons, 0x2u);  // the second mapped button
  EXPECT_THROW(parse_gamepad_report(std::vector<std::uint8_t>{0, 1}, g), HidReportError);
  g.dead_zone = 0.1f;
  EXPECT_FLOAT_EQ(parse_gamepad_report(std::vector<std::uint8_t>{0, 128, 0, 0, 0, 0}, g).axes[0], 0.f);  // centred
}

TEST(InputConfig, ParsesAndNamesTheJsonPath) {
  const InputConfig c = parse_input_config(nlohmann::json::parse(R"({"navigation": "walk", "spacemouse": {"vendor": "0x256f", "invert": ["rz"]},
      "dtrack": {"port": 5001, "head_body": 2, "calibration": {"unit": 0.001, "offset": [0, 0, 1]}}})"), "/input");
  EXPECT_EQ(c.mode(), NavigationMode::Walk);
  EXPECT_EQ(c.spacemouse->vendor, 0x256f);
  EXPECT_TRUE(c.spacemouse->invert[5]);
  EXPECT_EQ(c.dtrack->port, 5001);
  EXPECT_EQ(c.dtrack->calibration.offset, glm::vec3(0, 0, 1));
  EXPECT_EQ(parse_input_config(nlohmann::json::parse(R"({"dtrack": {}})"), "/input").mode(), NavigationMode::Fly);  // the CAVE default
  for (const auto& [text, path] : std::vector<std::pair<std::string, std::string>>{
           {R"({"navigation": "swim"})", "/input/navigation"},
           {R"({"spacemouse": {"vendor": "0xfffff"}})", "/input/spacemouse/vendor"},
           {R"({"spacemouse": {"invert": ["tw"]}})", "/input/spacemouse/invert/0"},
           {R"({"dtrack": {"port": 0}})", "/input/dtrack/port"},
           {R"({"dtrack": {"calibration": {"rotation": [0, 0, 0, 0]}}})", "/input/dtrack/calibration/rotation"},
           {R"({"gamepad": {"vendor": 1, "product": 2, "report_size": 4, "axes": [{"byte": 3, "bits": 16, "role": "tx"}]}})", "/input/gamepad/axes/0/byte"},
           {R"({"gamepad": {"vendor": 1}})", "/input/gamepad"},
           {R"({"joystick": {}})", "/input/joystick"}}) {
    try {
      parse_input_config(nlohmann::json::parse(text), "/input");
      FAIL() << text;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.path, path) << e.what();
    }
  }
}

// A tracker at loopback: 90 degrees about x turns its z-up room into ours (y up); millimetres.
DTrackConfig loopback_tracker() {
  DTrackConfig d;
  d.head_body = 1;
  d.wand_flystick = 0;
  d.calibration.unit = 0.001f;
  d.calibration.offset = {0.f, 0.f, 0.5f};
  d.calibration.rotation = glm::angleAxis(-glm::half_pi<float>(), glm::vec3(1, 0, 0));
  return d;
}

const char* kGoodPacket =
    "fr 120\n"
    "ts2 1700000000 250000 4200\n"
    "6dcal 2\n"
    "6d 2 [0 1.000][0 0 0][1 0 0 0 1 0 0 0 1] [1 0.900][100.0 -200.0 1700.0][0 1 0 -1 0 0 0 0 1]\n"
    "6df2 1 1 [0 1.000 8 2][500 0 1000][1 0 0 0 1 0 0 0 1][5 0.25 -1.0]\n";

InputFrame poll_until_packets(InputSession& s, std::size_t packets, std::uint64_t frame, double time) {
  InputFrame f;
  for (int tries = 0; tries < 200 && s.stats().tracker_packets < packets; ++tries) {
    f = s.poll(frame, time);
    if (s.stats().tracker_packets < packets) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return f;
}

TEST(DTrack, LoopbackPacketsGiveCalibratedHeadAndWand) {
  InputConfig config;
  config.dtrack = loopback_tracker();
  std::vector<std::string> log;
  InputSession s(config, nullptr, [&](const std::string& m) { log.push_back(m); }, 0);
  ASSERT_GT(s.tracker_port(), 0);
  send_udp_to_localhost(s.tracker_port(), kGoodPacket);
  const InputFrame f = poll_until_packets(s, 1, 0, 0.0);
  ASSERT_EQ(s.stats().tracker_packets, 1u);
  EXPECT_EQ(s.stats().tracker_dropped, 0u) << s.stats().last_drop;
  ASSERT_TRUE(f.head);
  // (100, -200, 1700) mm, z up: x = 0.1, y (up) = 1.7, z = 0.2 (tracker -y is towards +z), + 0.5 offset.
  EXPECT_NEAR(f.head->position.x, 0.1f, 1e-5f);
  EXPECT_NEAR(f.head->position.y, 1.7f, 1e-5f);
  EXPECT_NEAR(f.head->position.z, 0.7f, 1e-5f);
  // The body is turned 90 degrees about the tracker's vertical (z): in the room that is about
  // y, so the head looks along -x instead of -z, and its up stays up.
  const glm::vec3 forward = f.head->orientation * glm::vec3(0, 0, -1), up = f.head->orientation * glm::vec3(0, 1, 0);
  EXPECT_NEAR(forward.x, -1.f, 1e-5f);
  EXPECT_NEAR(up.y, 1.f, 1e-5f);
  ASSERT_TRUE(f.navigation.wand);
  EXPECT_NEAR(f.navigation.wand->position.x, 0.5f, 1e-5f);
  EXPECT_NEAR(f.navigation.wand->position.y, 1.0f, 1e-5f);
  EXPECT_TRUE(f.navigation.grab);  // button 0 of the mask 5
  EXPECT_FLOAT_EQ(f.navigation.wand_turn, 0.25f);
  EXPECT_FLOAT_EQ(f.navigation.wand_forward, -1.f);
  ASSERT_TRUE(f.tracker_latency);
  EXPECT_DOUBLE_EQ(*f.tracker_latency, 0.0042);
  ASSERT_TRUE(f.packet_arrival);
}

TEST(DTrack, MalformedPacketsAreDroppedAndCountedAndThePoseStays) {
  InputConfig config;
  config.dtrack = loopback_tracker();
  std::vector<std::string> log;
  InputSession s(config, nullptr, [&](const std::string& m) { log.push_back(m); }, 0);
  send_udp_to_localhost(s.tracker_port(), kGoodPacket);
  const InputFrame good = poll_until_packets(s, 1, 0, 0.0);
  ASSERT_TRUE(good.head);
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"fr 121\n6d 1 [1 1.0][100 -200]\n", "position block holds 2 numbers, not 3"},                          // missing fields
      {"fr 122\n6d 2 [1 1.0][0 0 0][1 0 0 0 1 0 0 0 1]\n", "expected the id and quality block"},              // wrong count
      {"fr 123\n6d 1 [1 1.0][0 zero 0][1 0 0 0 1 0 0 0 1]\n", "is not a number ('zero')"},                      // non-number
      {"fr 124\n6d 1 [1 1.0][0 0 0][1 0 0 0 1 0 0 0 1\n", "not closed (truncated packet?)"},                   // truncated
      {"6d 1 [1 1.0][0 0 0][1 0 0 0 1 0 0 0 1]\n", "no 'fr' line"},                                             // no frame
      {"fr 125\n6df2 1 1 [0 1.0 40 2][0 0 0][1 0 0 0 1 0 0 0 1][0 0 0]\n", "button count must be 0..32"},       // absurd count
      {std::string("fr 126\n") + std::string(kMaxDTrackPacket + 10, 'x'), "over 16384 bytes"},                 // oversized
  };
  for (std::size_t k = 0; k < bad.size(); ++k) send_udp_to_localhost(s.tracker_port(), bad[k].first);
  poll_until_packets(s, 1 + bad.size(), 1, 0.01);
  EXPECT_EQ(s.stats().tracker_packets, 1 + bad.size());
  EXPECT_EQ(s.stats().tracker_dropped, bad.size());
  // Each reason is what it says (the parser alone, for the message of each).
  for (std::size_t k = 0; k + 1 < bad.size(); ++k) {
    try {
      parse_dtrack_packet(bad[k].first);
      ADD_FAILURE() << "accepted bad packet " << k;
    } catch (const DTrackError& e) {
      EXPECT_NE(std::string(e.what()).find(bad[k].second), std::string::npos) << e.what();
    }
  }
  const InputFrame after = s.poll(2, 0.02);
  ASSERT_TRUE(after.head);
  EXPECT_EQ(after.head->position, good.head->position);  // never half-updated
  // Silence: the last pose holds, and it is said once.
  s.poll(3, 2.0);
  s.poll(4, 3.0);
  EXPECT_EQ(std::count_if(log.begin(), log.end(), [](const std::string& m) { return m.find("holding the last") != std::string::npos; }), 1);
  EXPECT_EQ(s.poll(5, 3.5).head->position, good.head->position);
}

// The hidapi boundary's test double: devices that can be plugged in and out.
class FakeHid final : public HidBackend {
 public:
  struct Device {
    HidDeviceInfo info;
    std::vector<std::vector<std::uint8_t>> pending;
    bool plugged = true, openable = true;
  };
  std::map<std::string, Device> devices;

  class Handle final : public HidHandle {
   public:
    Handle(FakeHid& hid, std::string path) : hid_(hid), path_(std::move(path)) {}
    int read(std::uint8_t* buffer, std::size_t size) override {
      Device& d = hid_.devices[path_];
      if (!d.plugged) return -1;
      if (d.pending.empty()) return 0;
      const std::vector<std::uint8_t> r = d.pending.front();
      d.pending.erase(d.pending.begin());
      std::memcpy(buffer, r.data(), std::min(size, r.size()));
      return int(std::min(size, r.size()));
    }

   private:
    FakeHid& hid_;
    std::string path_;
  };

  std::vector<HidDeviceInfo> enumerate() override {
    std::vector<HidDeviceInfo> out;
    for (const auto& [path, d] : devices)
      if (d.plugged) out.push_back(d.info);
    return out;
  }
  std::unique_ptr<HidHandle> open(const HidDeviceInfo& info, std::string& why) override {
    if (!devices[info.path].openable) {
      why = "no permission to open " + info.path;
      return nullptr;
    }
    return std::make_unique<Handle>(*this, info.path);
  }
};

FakeHid::Device spacemouse_device(const std::string& path) {
  FakeHid::Device d;
  d.info.path = path;
  d.info.vendor = 0x256f;
  d.info.product = 0xc635;
  d.info.product_name = "SpaceMouse Compact";
  return d;
}

TEST(Hotplug, UnplugWarnsOnceAndReplugPicksTheDeviceUpAgain) {
  auto hid = std::make_unique<FakeHid>();
  FakeHid& fake = *hid;
  fake.devices["/dev/hidraw3"] = spacemouse_device("/dev/hidraw3");
  InputConfig config;
  config.spacemouse = SpaceMouseConfig{};
  config.spacemouse->dead_zone = 0.f;
  std::vector<std::string> log;
  InputSession s(config, std::move(hid), [&](const std::string& m) { log.push_back(m); });
  fake.devices["/dev/hidraw3"].pending.push_back(report(1, {350, 0, 0, 0, 0, 0}));
  EXPECT_FLOAT_EQ(s.poll(0, 0.0).navigation.axes[0], 1.f);
  fake.devices["/dev/hidraw3"].plugged = false;  // unplugged
  for (int f = 1; f < 5; ++f) s.poll(std::uint64_t(f), 0.01 * f);  // the session keeps running
  EXPECT_EQ(std::count_if(log.begin(), log.end(), [](const std::string& m) { return m.find("disconnected") != std::string::npos; }), 1);
  // Plugged back in: picked up at the next rescan (every second).
  fake.devices["/dev/hidraw3"].plugged = true;
  fake.devices["/dev/hidraw3"].pending.push_back(report(1, {-350, 0, 0, 0, 0, 0}));
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  EXPECT_FLOAT_EQ(s.poll(6, 1.2).navigation.axes[0], -1.f);
  EXPECT_NE(log.back().find("again"), std::string::npos) << log.back();
}

// A SpaceMouse device of `hid` polled once, its messages into `log`.
HotplugDevice polled_once(FakeHid& hid, std::vector<std::string>& log) {
  HidMatch m;
  m.kind = "SpaceMouse";
  m.vendors = {0x256f};
  HotplugDevice d(hid, m, [&log](const std::string& s) { log.push_back(s); });
  d.poll(HotplugDevice::Clock::now(), [](const std::uint8_t*, std::size_t) {});
  return d;
}

// A wireless receiver lists several interfaces; the one that says it is a multi-axis
// controller is used, whatever order they come in.
TEST(Hotplug, TheMultiAxisInterfaceOfAReceiverIsPreferred) {
  FakeHid fake;
  for (int k = 0; k < 3; ++k) {
    FakeHid::Device d = spacemouse_device("/dev/hidraw" + std::to_string(k));
    d.info.usage_page = 0x01;
    d.info.usage = k == 2 ? 8 : 6;  // keyboard interfaces first, the multi-axis one last
    fake.devices[d.info.path] = d;
  }
  std::vector<std::string> log;
  HotplugDevice d = polled_once(fake, log);
  ASSERT_TRUE(d.connected());
  EXPECT_NE(log.back().find("/dev/hidraw2"), std::string::npos) << log.back();
}

TEST(Hotplug, MissingPermissionsNameTheUdevRule) {
  FakeHid fake;
  fake.devices["/dev/hidraw0"] = spacemouse_device("/dev/hidraw0");
  fake.devices["/dev/hidraw0"].openable = false;
  std::vector<std::string> log;
  HotplugDevice d = polled_once(fake, log);
  EXPECT_FALSE(d.connected());
  ASSERT_EQ(log.size(), 1u);
  EXPECT_NE(log[0].find("ATTRS{idVendor}==\"256f\""), std::string::npos) << log[0];
}

glm::mat4 home() { return glm::translate(glm::mat4(1.f), glm::vec3(0.f, 1.f, -1.f)); }

TEST(Navigation, ModesMoveTheWorldAsTheViewerMoves) {
  // Orbit: a turn keeps the scene's centre where it is.
  Navigation orbit(home(), glm::vec3(0.f), 0.5f, NavigationMode::Orbit, 1.f);
  NavigationInput in;
  in.dt = 0.1;
  in.axes[4] = 1.f;
  orbit.update(in);
  const glm::vec4 centre = orbit.room_from_world() * glm::vec4(0, 0, 0, 1);
  EXPECT_NEAR(glm::distance(glm::vec3(centre), glm::vec3(0, 1, -1)), 0.f, 1e-6f);
  EXPECT_GT(glm::distance(glm::vec3(orbit.room_from_world() * glm::vec4(1, 0, 0, 1)), glm::vec3(1, 1, -1)), 0.01f);
  // Fly: moving forward (-z) for 1 s at speed 1 brings the world 1 scene radius closer.
  Navigation fly(home(), glm::vec3(0.f), 0.5f, NavigationMode::Fly, 1.f);
  NavigationInput forward;
  forward.dt = 0.25;
  forward.axes[2] = -1.f;
  for (int k = 0; k < 4; ++k) fly.update(forward);
  EXPECT_NEAR((fly.room_from_world() * glm::vec4(0, 0, 0, 1)).z, -1.f + 0.5f, 1e-5f);
  // Walk: no vertical motion.
  Navigation walk(home(), glm::vec3(0.f), 0.5f, NavigationMode::Walk, 1.f);
  NavigationInput up;
  up.dt = 0.25;
  up.axes[1] = 1.f;
  walk.update(up);
  EXPECT_EQ(walk.room_from_world(), home());
  // Grab: the world follows the wand; let go and it stays; reset brings it home.
  NavigationInput grab;
  grab.grab = true;
  grab.wand = HeadPose{{0.f, 1.f, 0.f}, glm::quat(1, 0, 0, 0)};
  walk.update(grab);
  grab.wand->position.x += 0.3f;
  walk.update(grab);
  EXPECT_NEAR((walk.room_from_world() * glm::vec4(0, 0, 0, 1)).x, 0.3f, 1e-6f);
  walk.update(NavigationInput{});
  EXPECT_NEAR((walk.room_from_world() * glm::vec4(0, 0, 0, 1)).x, 0.3f, 1e-6f);
  NavigationInput reset;
  reset.reset = true;
  walk.update(reset);
  EXPECT_EQ(walk.room_from_world(), home());
}

// A live session with a SpaceMouse and a tracker is recorded; played back twice it gives the
// same navigation matrices as live, bit for bit.
TEST(Recording, PlaybackIsFrameExactAndDeterministic) {
  const std::string path = std::string(FC_TEST_SCRATCH_DIR) + "/session_input.jsonl";
  auto hid = std::make_unique<FakeHid>();
  FakeHid& fake = *hid;
  fake.devices["/dev/hidraw1"] = spacemouse_device("/dev/hidraw1");
  InputConfig config;
  config.spacemouse = SpaceMouseConfig{};
  config.dtrack = loopback_tracker();
  config.navigation = NavigationMode::Fly;
  const double dt = 1.0 / 60.0;
  auto drive = [&](InputSession& s, bool live) {
    Navigation nav(home(), glm::vec3(0.f), 0.5f, config.mode(), config.speed);
    std::vector<glm::mat4> matrices;
    for (std::uint64_t f = 0; f < 40; ++f) {
      if (live) {
        fake.devices["/dev/hidraw1"].pending.push_back(report(1, {int(8 * f), -int(5 * f), 200, 30, int(f), -40}));
        if (f % 3 == 0) {
          char packet[256];
          std::snprintf(packet, sizeof packet, "fr %d\n6d 1 [1 1.0][%d 0 1700][1 0 0 0 0 1 0 -1 0]\n6df2 1 1 [0 1.0 4 2][0 0 1000][1 0 0 0 1 0 0 0 1][%d 0.5 %s]\n",
                        int(f), int(10 * f), f > 20 && f < 30 ? 1 : 0, f % 2 ? "0.2" : "-0.1");
          send_udp_to_localhost(s.tracker_port(), packet);
          const std::size_t want = s.stats().tracker_packets + 1;
          for (int t = 0; t < 200 && s.stats().tracker_packets < want; ++t) {
            InputFrame in = s.poll(f, double(f) * dt);
            in.navigation.dt = dt;
            if (s.stats().tracker_packets >= want) {
              nav.update(in.navigation);
              break;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
          }
          matrices.push_back(nav.room_from_world());
          continue;
        }
      }
      InputFrame in = s.poll(f, double(f) * dt);
      in.navigation.dt = dt;
      nav.update(in.navigation);
      matrices.push_back(nav.room_from_world());
    }
    return matrices;
  };
  std::vector<glm::mat4> live;
  {
    InputSession s(config, std::move(hid), [](const std::string&) {}, 0);
    InputRecorder recorder(path);
    s.record_to(&recorder);
    live = drive(s, true);
  }
  const InputRecording recording = read_input_recording(path);
  EXPECT_GT(recording.events.size(), 50u);
  InputSession first(config, recording, [](const std::string&) {}), second(config, recording, [](const std::string&) {});
  const std::vector<glm::mat4> a = drive(first, false), b = drive(second, false);
  ASSERT_EQ(a.size(), live.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::mat4)), 0);
  EXPECT_EQ(std::memcmp(a.data(), live.data(), a.size() * sizeof(glm::mat4)), 0);
  EXPECT_NE(a.front(), a.back());  // it did move
}

// The simulator's wand travels as "wand" events: a pose and flystick-numbered buttons.
TEST(Recording, SimulatedWandEventsGiveTheWandAndItsButtons) {
  InputRecording r;
  r.events.push_back({0, 0.0, InputSource::Wand, "0.25 1.3 -0.2 1 0 0 0 1"});
  r.events.push_back({1, 0.1, InputSource::Wand, "not a pose"});
  r.events.push_back({2, 0.2, InputSource::Wand, "0.25 1.3 -0.2 1 0 0 0 2"});
  InputSession s(InputConfig{}, r, [](const std::string&) {});
  const InputFrame f0 = s.poll(0, 0.0);
  ASSERT_TRUE(f0.navigation.wand);
  EXPECT_EQ(f0.navigation.wand->position, glm::vec3(0.25f, 1.3f, -0.2f));
  EXPECT_TRUE(f0.navigation.grab);  // button 0: grab
  const InputFrame f1 = s.poll(1, 0.1);
  EXPECT_EQ(s.stats().hid_dropped, 1u);
  EXPECT_TRUE(f1.navigation.grab);  // the bad event changed nothing
  const InputFrame f2 = s.poll(2, 0.2);
  EXPECT_FALSE(f2.navigation.grab);
  EXPECT_TRUE(f2.navigation.pick);  // button 1: pick, pressed this frame
  EXPECT_FALSE(s.poll(3, 0.3).navigation.pick);  // held is not pressed again
  // The simulator's head, live: recorded when it moves, and played back.
  const std::string path = std::string(FC_TEST_SCRATCH_DIR) + "/simulated_head.jsonl";
  const HeadPose moved{{0.4f, 1.6f, 0.3f}, glm::angleAxis(0.3f, glm::vec3(0, 1, 0))};
  {
    InputSession live(InputConfig{}, nullptr, [](const std::string&) {});
    InputRecorder recorder(path);
    live.record_to(&recorder);
    EXPECT_FALSE(live.poll(0, 0.0).head);
    EXPECT_EQ(live.poll(1, 0.1, {}, {}, moved).head->position, moved.position);
  }
  InputSession replay(InputConfig{}, read_input_recording(path), [](const std::string&) {});
  EXPECT_FALSE(replay.poll(0, 0.0).head);
  const InputFrame h = replay.poll(1, 0.1);
  ASSERT_TRUE(h.head);
  EXPECT_EQ(h.head->position, moved.position);
  EXPECT_NEAR(glm::dot(h.head->orientation, moved.orientation), 1.f, 1e-6f);
}

TEST(Recording, BadFilesNameTheLine) {
  const std::string path = std::string(FC_TEST_SCRATCH_DIR) + "/bad_input.jsonl";
  auto write = [&](const std::string& text) { std::ofstream(path) << text; };
  auto expect = [&](const std::string& fragment) {
    try {
      read_input_recording(path);
      FAIL() << "accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  write("{\"something\": 1}\n");
  expect("line 1: not a flowcave input recording");
  write("{\"flowcave_input_recording\": 1}\n{\"frame\": 1, \"time\": 0, \"source\": \"mouse\", \"data\": \"\"}\n");
  expect("line 2: /source: 'mouse'");
  write("{\"flowcave_input_recording\": 1}\n{\"frame\": 1, \"time\": 0, \"source\": \"spacemouse\", \"data\": \"0g\"}\n");
  expect("line 2: /data: 'g' is not a hex digit");
  write("{\"flowcave_input_recording\": 1}\n{\"frame\": 3, \"time\": 0, \"source\": \"keys\", \"data\": \"0 0 0 0 0 0 0\"}\n{\"frame\": 2, \"time\": 0, \"source\": \"keys\", \"data\": \"\"}\n");
  expect("line 3: /frame: goes back");
}

TEST(Desktop, KeysAndDragsAreTheSixAxes) {
  DesktopInput before, now;
  now.keys = kKeyForward | kKeyTurnLeft | kKeyHome;
  SixAxis k = desktop_axes(now, before);
  EXPECT_EQ(k.axes[2], -1.f);  // forward is -z
  EXPECT_EQ(k.axes[4], 1.f);   // turning left is about +y
  EXPECT_EQ(k.buttons, 1u << unsigned(InputAction::Reset));
  before.dragging = now.dragging = true;
  now.keys = 0;
  before.cursor = {100, 100};
  now.cursor = {125, 100};  // half of full deflection to the right: the world turns right
  k = desktop_axes(now, before);
  EXPECT_FLOAT_EQ(k.axes[4], -0.5f);
  EXPECT_EQ(k.axes[3], 0.f);
}

// Picking: the wand's ray from (0, 0, 5) down -z passes 0.01 from line 1's vertex (0.01, 0, 0)
// and 0.2 from line 0's; the nearest within the limit is reported, none beyond it.
TEST(Picking, TheNearestLineToTheRay) {
  Scene scene;
  LineSurface s;
  s.lines.positions = {{0.2f, 0.f, 0.f}, {0.2f, 1.f, 0.f}, {0.01f, 0.f, 0.f}, {0.5f, 0.5f, 0.f}};
  s.lines.offsets = {0, 2, 4};
  s.lines.color_value = {0.f, 0.f, 0.75f, 0.f};
  s.lines.opacity_value = s.lines.arc_length = {0.f, 0.f, 0.f, 0.f};
  scene.lines.push_back(s);
  const std::optional<LinePick> p = pick_nearest_line(scene, {0, 0, 5}, {0, 0, -2}, 0.05f);
  ASSERT_TRUE(p);
  EXPECT_TRUE(p->drawn);
  EXPECT_EQ(p->line, 1u);
  EXPECT_NEAR(p->distance, 0.01f, 1e-6f);
  EXPECT_NEAR(p->along, 5.f, 1e-6f);
  EXPECT_EQ(p->value, 0.75f);
  EXPECT_FALSE(pick_nearest_line(scene, {0, 0, 5}, {0, 0, 1}, 0.05f));    // pointing away
  EXPECT_FALSE(pick_nearest_line(scene, {3, 0, 5}, {0, 0, -1}, 0.05f));   // nothing near
  LineSet lines;
  const glm::vec3 a[] = {{0.2f, 0, 0}, {0.2f, 1, 0}}, b[] = {{0.01f, 0, 0}, {0.5f, 0.5f, 0}};
  append_line(lines, a, 2);
  append_line(lines, b, 2);
  lines.set_line_attribute("length", {1.f, 0.7f});
  EXPECT_NE(describe_pick(*p, &lines).find("line 1 of drawn lines 0"), std::string::npos);
  EXPECT_NE(describe_pick(*p, &lines).find("length 0.7"), std::string::npos) << describe_pick(*p, &lines);
}

}  // namespace
}  // namespace fc

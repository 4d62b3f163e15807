#pragma once
// ART DTrack over UDP, ASCII protocol: each packet is lines of "fr <frame>", "ts <seconds>",
// "ts2 <seconds> <microseconds> [<latency microseconds>]", "6dcal <n>",
// "6d <n> [id quality][x y z][9 rotation values] ..." (position in mm, the rotation matrix
// column by column) and "6df2 <calibrated> <n> [id quality buttons joysticks][x y z][9][button
// words... joystick values...] ...". Unknown lines are skipped (newer DTracks add some). A
// malformed or truncated packet is an error naming the line and what is wrong: the caller
// drops it whole, so a pose is never half-updated.
#include <chrono>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "config/display.h"
#include "config/input_config.h"

namespace fc {

struct DTrackError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline constexpr std::size_t kMaxDTrackPacket = 16384;  // bytes; larger is refused as malformed

struct TrackedPose {
  int id = 0;
  float quality = 0.f;   // < 0: not tracked in this frame
  glm::vec3 position{0.f};  // tracker units (mm)
  glm::mat3 rotation{1.f};
};

struct Flystick {
  TrackedPose pose;
  std::uint32_t buttons = 0;  // bit i: button i pressed
  std::vector<float> joystick;  // each -1 .. 1
};

struct DTrackFrame {
  std::uint64_t frame = 0;
  std::optional<double> timestamp;      // seconds (ts, or ts2's seconds + microseconds)
  std::optional<double> latency;        // seconds, from ts2 when the tracker reports it
  std::vector<TrackedPose> bodies;      // as listed, tracked or not
  std::vector<Flystick> flysticks;
  const TrackedPose* body(int id) const;
  const Flystick* flystick(int id) const;
};

// Throws DTrackError naming the line ("line 3 (6d): body 1: the rotation block holds 8 numbers, not 9").
DTrackFrame parse_dtrack_packet(std::string_view packet);

// A tracked pose in the room: position = rotation * (unit * p) + offset; the orientation is
// the body's rotation expressed in room axes (rotation * body * rotation^-1): a body at the
// identity is aligned with the tracker's axes, so with the room's.
HeadPose room_pose(const TrackedPose& pose, const TrackingCalibration& calibration);

// A UDP socket bound to a port on every interface, read without blocking.
class UdpReceiver {
 public:
  explicit UdpReceiver(int port);  // 0: any free port; throws std::runtime_error saying why
  ~UdpReceiver();
  UdpReceiver(const UdpReceiver&) = delete;
  UdpReceiver& operator=(const UdpReceiver&) = delete;
  int port() const { return port_; }
  struct Datagram {
    std::string data;
    std::chrono::steady_clock::time_point arrival;  // when the kernel received it
  };
  // The next pending datagram, or nothing. A datagram longer than `limit` comes back cut to
  // limit + 1 bytes, so its size says it was too long.
  std::optional<Datagram> receive(std::size_t limit = kMaxDTrackPacket);

 private:
  int socket_ = -1;
  int port_ = 0;
};

// Sends one datagram to 127.0.0.1:port (tests and the input benchmark play the tracker).
void send_udp_to_localhost(int port, std::string_view datagram);

}  // namespace fc

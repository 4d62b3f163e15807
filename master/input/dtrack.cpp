#include "master/input/dtrack.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <unistd.h>

#include <ctime>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>

#include <glm/gtc/quaternion.hpp>

namespace fc {

namespace {

// Reads numbers and [...] blocks from one line.
class LineReader {
 public:
  LineReader(std::string_view text, std::string where) : rest_(text), where_(std::move(where)) {}

  [[noreturn]] void fail(const std::string& what) const { throw DTrackError(where_ + ": " + what); }

  double number(const char* what) {
    skip_space();
    if (rest_.empty()) fail(std::string("missing ") + what);
    double value = 0.0;
    const char* end = rest_.data() + rest_.size();
    const auto [ptr, ec] = std::from_chars(rest_.data(), end, value);
    if (ec != std::errc() || ptr == rest_.data()) fail(std::string(what) + " is not a number ('" + std::string(token()) + "')");
    if (!std::isfinite(value)) fail(std::string(what) + " is not finite");
    rest_.remove_prefix(std::size_t(ptr - rest_.data()));
    return value;
  }
  long integer(const char* what, long lo, long hi) {
    const double x = number(what);
    if (x != std::floor(x) || x < double(lo) || x > double(hi)) fail(std::string(what) + " must be an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
    return long(x);
  }
  // A "[a b c]" block of exactly n numbers.
  std::vector<double> block(std::size_t n, const char* what) {
    skip_space();
    if (rest_.empty() || rest_.front() != '[') fail(std::string("expected the ") + what + " block '['");
    const std::size_t close = rest_.find(']');
    if (close == std::string_view::npos) fail(std::string("the ") + what + " block is not closed (truncated packet?)");
    LineReader inner(rest_.substr(1, close - 1), where_);
    std::vector<double> v;
    while (!inner.at_end()) v.push_back(inner.number(what));
    if (v.size() != n) fail(std::string("the ") + what + " block holds " + std::to_string(v.size()) + " numbers, not " + std::to_string(n));
    rest_.remove_prefix(close + 1);
    return v;
  }
  bool at_end() {
    skip_space();
    return rest_.empty();
  }
  void expect_end() {
    if (!at_end()) fail("unexpected '" + std::string(token()) + "' at the end of the line");
  }

 private:
  void skip_space() {
    while (!rest_.empty() && (rest_.front() == ' ' || rest_.front() == '\t' || rest_.front() == '\r')) rest_.remove_prefix(1);
  }
  std::string_view token() const { return rest_.substr(0, std::min<std::size_t>(rest_.find_first_of(" []\t"), 24)); }
  std::string_view rest_;
  std::string where_;
};

TrackedPose pose_from(int id, double quality, const std::vector<double>& p, const std::vector<double>& r) {
  TrackedPose t;
  t.id = id;
  t.quality = float(quality);
  t.position = glm::vec3(float(p[0]), float(p[1]), float(p[2]));
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) t.rotation[c][k] = float(r[std::size_t(3 * c + k)]);  // column by column
  return t;
}

}  // namespace

const TrackedPose* DTrackFrame::body(int id) const {
  for (const TrackedPose& b : bodies)
    if (b.id == id) return &b;
  return nullptr;
}

const Flystick* DTrackFrame::flystick(int id) const {
  for (const Flystick& f : flysticks)
    if (f.pose.id == id) return &f;
  return nullptr;
}

DTrackFrame parse_dtrack_packet(std::string_view packet) {
  if (packet.size() > kMaxDTrackPacket) throw DTrackError("packet of " + std::to_string(packet.size()) + " bytes or more is over the " + std::to_string(kMaxDTrackPacket) + "-byte limit");
  if (packet.find('\0') != std::string_view::npos) throw DTrackError("packet holds a NUL byte: not DTrack ASCII");
  DTrackFrame f;
  bool have_frame = false;
  std::size_t line_no = 0;
  while (!packet.empty()) {
    const std::size_t eol = packet.find('\n');
    std::string_view line = packet.substr(0, eol);
    packet.remove_prefix(eol == std::string_view::npos ? packet.size() : eol + 1);
    ++line_no;
    const std::size_t space = line.find(' ');
    const std::string_view key = line.substr(0, space);
    if (key.empty() || key == "\r") continue;
    LineReader in(space == std::string_view::npos ? std::string_view() : line.substr(space + 1), "line " + std::to_string(line_no) + " (" + std::string(key) + ")");
    if (key == "fr") {
      f.frame = std::uint64_t(in.integer("frame counter", 0, 1L << 53));
      have_frame = true;
      in.expect_end();
    } else if (key == "ts") {
      f.timestamp = in.number("timestamp");
      in.expect_end();
    } else if (key == "ts2") {
      const double s = double(in.integer("timestamp seconds", 0, 1L << 40)), us = double(in.integer("timestamp microseconds", 0, 999999));
      f.timestamp = s + us * 1e-6;
      if (!in.at_end()) f.latency = double(in.integer("latency", 0, 1L << 31)) * 1e-6;
      in.expect_end();
    } else if (key == "6dcal") {
      in.integer("calibrated bodies", 0, 1 << 20);
      in.expect_end();
    } else if (key == "6d") {
      const long n = in.integer("body count", 0, 1024);
      for (long b = 0; b < n; ++b) {
        const std::vector<double> head = in.block(2, "id and quality");
        if (head[0] != std::floor(head[0]) || head[0] < 0 || head[0] > 1e6) in.fail("body " + std::to_string(b) + ": bad id");
        const std::vector<double> pos = in.block(3, "position"), rot = in.block(9, "rotation");
        f.bodies.push_back(pose_from(int(head[0]), head[1], pos, rot));
      }
      in.expect_end();
    } else if (key == "6df2") {
      in.integer("calibrated flysticks", 0, 1024);
      const long n = in.integer("flystick count", 0, 1024);
      for (long s = 0; s < n; ++s) {
        const std::vector<double> head = in.block(4, "id, quality, buttons and joysticks");
        if (head[0] != std::floor(head[0]) || head[0] < 0 || head[0] > 1e6) in.fail("flystick " + std::to_string(s) + ": bad id");
        const double buttons = head[2], sticks = head[3];
        if (buttons != std::floor(buttons) || buttons < 0 || buttons > 32) in.fail("flystick " + std::to_string(s) + ": button count must be 0..32");
        if (sticks != std::floor(sticks) || sticks < 0 || sticks > 16) in.fail("flystick " + std::to_string(s) + ": joystick count must be 0..16");
        const std::vector<double> pos = in.block(3, "position"), rot = in.block(9, "rotation");
        Flystick fs;
        fs.pose = pose_from(int(head[0]), head[1], pos, rot);
        const std::size_t words = (std::size_t(buttons) + 31) / 32;
        const std::vector<double> rest = in.block(words + std::size_t(sticks), "buttons and joysticks");
        if (words) {
          if (rest[0] != std::floor(rest[0]) || rest[0] < 0 || rest[0] > 4294967295.0) in.fail("flystick " + std::to_string(s) + ": the button word is not a 32-bit integer");
          fs.buttons = std::uint32_t(rest[0]);
        }
        for (std::size_t k = words; k < rest.size(); ++k) fs.joystick.push_back(float(std::clamp(rest[k], -1.0, 1.0)));
        f.flysticks.push_back(std::move(fs));
      }
      in.expect_end();
    }
    // anything else: a record type this reader does not use
  }
  if (!have_frame) throw DTrackError("no 'fr' line: not a DTrack frame (or truncated before it)");
  return f;
}

HeadPose room_pose(const TrackedPose& p, const TrackingCalibration& k) {
  HeadPose h;
  h.position = k.rotation * (k.unit * p.position) + k.offset;
  // A change of basis: a body at the identity is aligned with the tracker's axes, which the
  // calibration maps onto the room's, so it is at the identity in the room too.
  h.orientation = glm::normalize(k.rotation * glm::quat_cast(p.rotation) * glm::conjugate(k.rotation));
  return h;
}

UdpReceiver::UdpReceiver(int port) {
  socket_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (socket_ < 0) throw std::runtime_error(std::string("UDP socket: ") + std::strerror(errno));
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_ANY);
  a.sin_port = htons(std::uint16_t(port));
  if (::bind(socket_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    const std::string why = std::strerror(errno);
    ::close(socket_);
    throw std::runtime_error("cannot listen for the tracker on UDP port " + std::to_string(port) + ": " + why);
  }
  socklen_t len = sizeof a;
  ::getsockname(socket_, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = ntohs(a.sin_port);
  const int on = 1;  // the kernel's arrival time of each datagram: the latency starts there
  ::setsockopt(socket_, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on);
}

UdpReceiver::~UdpReceiver() {
  if (socket_ >= 0) ::close(socket_);
}

std::optional<UdpReceiver::Datagram> UdpReceiver::receive(std::size_t limit) {
  Datagram d;
  d.data.assign(limit + 1, '\0');
  iovec io{d.data.data(), d.data.size()};
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec))];
  msghdr m{};
  m.msg_iov = &io;
  m.msg_iovlen = 1;
  m.msg_control = control;
  m.msg_controllen = sizeof control;
  const ssize_t n = ::recvmsg(socket_, &m, MSG_TRUNC);
  if (n < 0) return std::nullopt;  // EAGAIN: nothing pending (or an error we treat the same)
  d.data.resize(std::min<std::size_t>(std::size_t(n), limit + 1));
  const auto steady_now = std::chrono::steady_clock::now();
  d.arrival = steady_now;
  for (cmsghdr* c = CMSG_FIRSTHDR(&m); c; c = CMSG_NXTHDR(&m, c))
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
      timespec ts;
      std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
      timespec now;
      ::clock_gettime(CLOCK_REALTIME, &now);
      const double ago = double(now.tv_sec - ts.tv_sec) + 1e-9 * double(now.tv_nsec - ts.tv_nsec);  // in the kernel's realtime clock
      if (ago >= 0.0 && ago < 10.0) d.arrival = steady_now - std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(ago));
    }
  return d;
}

void send_udp_to_localhost(int port, std::string_view datagram) {
  const int s = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (s < 0) throw std::runtime_error(std::string("UDP socket: ") + std::strerror(errno));
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(std::uint16_t(port));
  const ssize_t n = ::sendto(s, datagram.data(), datagram.size(), 0, reinterpret_cast<sockaddr*>(&a), sizeof a);
  const int err = errno;
  ::close(s);
  if (n < 0) throw std::runtime_error(std::string("UDP send: ") + std::strerror(err));
}

}  // namespace fc

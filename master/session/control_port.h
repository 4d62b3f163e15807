#pragma once
// The control port (--control PORT): JSON lines over TCP, polled by the session once per frame
// (no thread). Each line a client sends is one edit; the session answers each with one line.
// Bounded on every side: at most `max_clients` connections (the next is told so and closed),
// lines of at most kMaxLineBytes (a longer one is answered with an error and skipped to its
// newline), and replies a client does not read are dropped with the client once kMaxPendingBytes
// wait for it. A client that disconnects mid-line changes nothing: its half line is discarded.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace fc {

class ControlPort {
 public:
  static constexpr std::size_t kMaxLineBytes = 64 * 1024;
  static constexpr std::size_t kMaxPendingBytes = 1024 * 1024;

  // Listens on `bind_address` (an IPv4 address; 127.0.0.1 keeps it to this machine) at `port`
  // (0: a free one). Throws std::runtime_error naming the address and port.
  ControlPort(const std::string& bind_address, int port, int max_clients = 8);
  ~ControlPort();
  ControlPort(const ControlPort&) = delete;
  ControlPort& operator=(const ControlPort&) = delete;

  int port() const { return port_; }
  std::size_t clients() const { return clients_.size(); }

  struct Line {
    std::uint64_t client = 0;
    std::string text;  // without its newline
  };
  // Accepts new clients, reads what came, and returns the complete lines in arrival order.
  std::vector<Line> poll();
  // One line (a newline is added) to one client, or to every client.
  void reply(std::uint64_t client, const std::string& line);
  void broadcast(const std::string& line);

 private:
  struct Client {
    int fd = -1;
    std::uint64_t id = 0;
    std::string in, out;
    bool skipping = false;  // inside an oversized line: dropped up to its newline
    bool eof = false;       // it sent all it will; closed once its replies are out
    bool closed = false;
  };
  void send_pending(Client& c);
  int fd_ = -1;
  int port_ = 0;
  int max_clients_;
  std::uint64_t next_id_ = 1;
  std::vector<Client> clients_;
};

}  // namespace fc

#include "master/session/control_port.h"

#include <arpa/inet.h>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <netinet/in.h>
#include <stdexcept>
#include <sys/socket.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

namespace fc {

namespace {
std::string error_line(const std::string& why) { return nlohmann::json{{"status", "error"}, {"error", why}}.dump(); }

void set_nonblocking(int fd) { fcntl(fd, F_SETFL, fcntl(fd, F_GETFL, 0) | O_NONBLOCK); }
}  // namespace

ControlPort::ControlPort(const std::string& bind_address, int port, int max_clients) : max_clients_(max_clients) {
  const std::string where = bind_address + ":" + std::to_string(port);
  if (port < 0 || port > 65535) throw std::runtime_error("control port " + where + ": the port must be in 0..65535");
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(std::uint16_t(port));
  if (inet_pton(AF_INET, bind_address.c_str(), &a.sin_addr) != 1) throw std::runtime_error("control port " + where + ": '" + bind_address + "' is not an IPv4 address");
  fd_ = socket(AF_INET, SOCK_STREAM, 0);
  if (fd_ < 0) throw std::runtime_error("control port " + where + ": " + std::strerror(errno));
  const int yes = 1;
  setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  if (bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0 || listen(fd_, 16) != 0) {
    const std::string why = std::strerror(errno);
    close(fd_);
    throw std::runtime_error("control port " + where + ": " + why);
  }
  socklen_t n = sizeof a;
  getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &n);
  port_ = ntohs(a.sin_port);
  set_nonblocking(fd_);
}

ControlPort::~ControlPort() {
  for (Client& c : clients_) close(c.fd);
  if (fd_ >= 0) close(fd_);
}

std::vector<ControlPort::Line> ControlPort::poll() {
  for (;;) {  // new clients
    const int fd = accept(fd_, nullptr, nullptr);
    if (fd < 0) break;
    set_nonblocking(fd);
    if (int(clients_.size()) >= max_clients_) {
      const std::string line = error_line("too many clients (at most " + std::to_string(max_clients_) + ")") + "\n";
      (void)!send(fd, line.data(), line.size(), MSG_NOSIGNAL);
      close(fd);
      continue;
    }
    clients_.push_back(Client{fd, next_id_++, {}, {}, false, false, false});
  }
  std::vector<Line> lines;
  char buffer[16384];
  for (Client& c : clients_) {
    if (c.eof) {  // done sending since an earlier poll, whose lines have been answered
      send_pending(c);
      if (c.out.empty()) c.closed = true;
      continue;
    }
    for (;;) {
      const ssize_t got = recv(c.fd, buffer, sizeof buffer, 0);
      if (got > 0) {
        c.in.append(buffer, std::size_t(got));
        if (c.in.size() > 4 * kMaxLineBytes) break;  // a flood: the rest waits for the next poll
        continue;
      }
      // The client is done sending (its half line, if any, dies with it) but still reads the
      // replies to its complete lines; an error ends it at once.
      if (got == 0) c.eof = true;
      else if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) c.closed = true;
      break;
    }
    std::size_t start = 0;
    for (std::size_t nl; (nl = c.in.find('\n', start)) != std::string::npos; start = nl + 1) {
      if (c.skipping) {
        c.skipping = false;
        continue;
      }
      std::string text = c.in.substr(start, nl - start);
      if (!text.empty() && text.back() == '\r') text.pop_back();
      if (text.size() > kMaxLineBytes) reply(c.id, error_line("line of " + std::to_string(text.size()) + " bytes; at most " + std::to_string(kMaxLineBytes)));
      else lines.push_back({c.id, std::move(text)});
    }
    c.in.erase(0, start);
    if (!c.skipping && c.in.size() > kMaxLineBytes) {
      reply(c.id, error_line("line longer than " + std::to_string(kMaxLineBytes) + " bytes; skipped to its end"));
      c.skipping = true;
    }
    if (c.skipping || c.eof) c.in.clear();
    send_pending(c);
  }
  std::erase_if(clients_, [](const Client& c) {
    if (c.closed) close(c.fd);
    return c.closed;
  });
  return lines;
}

void ControlPort::send_pending(Client& c) {
  while (!c.out.empty() && !c.closed) {
    const ssize_t sent = send(c.fd, c.out.data(), c.out.size(), MSG_NOSIGNAL);
    if (sent > 0) {
      c.out.erase(0, std::size_t(sent));
    } else {
      if (sent < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) c.closed = true;
      break;
    }
  }
  if (c.out.size() > kMaxPendingBytes) c.closed = true;  // it stopped reading
}

void ControlPort::reply(std::uint64_t client, const std::string& line) {
  for (Client& c : clients_) {
    if (c.id != client) continue;
    c.out += line + "\n";
    send_pending(c);
  }
}

void ControlPort::broadcast(const std::string& line) {
  for (Client& c : clients_) {
    c.out += line + "\n";
    send_pending(c);
  }
}

}  // namespace fc

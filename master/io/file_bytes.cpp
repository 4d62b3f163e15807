#include "master/io/file_bytes.h"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sys/stat.h>
#include <unistd.h>

#include "master/io/input_error.h"
#include "master/io/read_limits.h"

namespace fc {

namespace {
// Closes a POSIX file descriptor at scope end.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};
}  // namespace

std::string read_file(const std::filesystem::path& path) {
  // O_NONBLOCK: a FIFO (or a device) at the path must not hang the open; only regular files
  // are read at all, so a directory or a pipe gets a message instead of a hang or bad_alloc.
  Fd f{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (f.fd < 0) throw InputError(path, std::string("cannot open: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) throw InputError(path, std::string("cannot read: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw InputError(path, "is a folder, not a file");
  if (!S_ISREG(st.st_mode)) throw InputError(path, "is not a regular file (a pipe, socket or device?)");
  check_allocation(path, std::uint64_t(st.st_size), "reading the file");
  // Reads blocking from here on (a regular file never blocks, but clear the flag anyway).
  ::fcntl(f.fd, F_SETFL, ::fcntl(f.fd, F_GETFL) & ~O_NONBLOCK);
  std::string s(std::size_t(st.st_size), '\0');
  std::size_t at = 0;
  while (at < s.size()) {
    const ssize_t n = ::read(f.fd, s.data() + at, s.size() - at);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(path, std::string("read failed: ") + std::strerror(errno));
    if (n == 0) break;  // shrank while we read
    at += std::size_t(n);
  }
  s.resize(at);
  return s;
}

std::string temporary_suffix() {
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0 || !host[0]) std::snprintf(host, sizeof host, "localhost");
  for (char* c = host; *c; ++c)
    if (*c == '/' || *c == '-') *c = '_';
  return ".tmp-" + std::string(host) + "-" + std::to_string(::getpid());
}

std::size_t remove_stale_temporaries(const std::filesystem::path& dir) {
  std::error_code ec;
  std::size_t removed = 0;
  const std::string mine = temporary_suffix();
  const std::string prefix = mine.substr(0, mine.rfind('-') + 1);  // ".tmp-HOST-"
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const std::size_t at = name.rfind(prefix);
    if (at == std::string::npos) continue;
    const std::string pid_text = name.substr(at + prefix.size());
    if (pid_text.empty() || pid_text.find_first_not_of("0123456789") != std::string::npos || pid_text.size() > 9) continue;
    const pid_t pid = pid_t(std::stol(pid_text));
    // Only this machine's writers can be asked whether they live (a shared folder may hold
    // another machine's files, with another prefix).
    if (pid > 0 && ::kill(pid, 0) != 0 && errno == ESRCH && std::filesystem::remove(e.path(), ec)) ++removed;
  }
  return removed;
}

void write_file_atomic(const std::filesystem::path& path, const std::function<void(std::ostream&)>& fill) {
  std::filesystem::path tmp = path;
  tmp += temporary_suffix();
  try {
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw std::runtime_error(tmp.string() + ": cannot create: " + std::strerror(errno));
      fill(out);
      out.flush();
      if (!out) throw std::runtime_error(path.string() + ": write failed (disk full?)");
    }
    std::filesystem::rename(tmp, path);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
}

}  // namespace fc

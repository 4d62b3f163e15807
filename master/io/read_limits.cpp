#include "master/io/read_limits.h"

#include <cstdio>
#include <cstdlib>
#include <unistd.h>

#include "master/io/input_error.h"

namespace fc {

std::optional<std::uint64_t> checked_product(std::initializer_list<std::uint64_t> factors) {
  std::uint64_t p = 1;
  for (const std::uint64_t f : factors)
    if (__builtin_mul_overflow(p, f, &p)) return std::nullopt;
  return p;
}

std::uint64_t reader_memory_limit() {
  if (const char* mb = std::getenv("FLOWCAVE_READ_LIMIT_MB"); mb && *mb) {
    char* end = nullptr;
    const unsigned long long v = std::strtoull(mb, &end, 10);
    if (end && *end == '\0' && v > 0 && v < (1ull << 44)) return std::uint64_t(v) << 20;
  }
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return std::uint64_t(8) << 30;  // unknown: 8 GiB
  return std::uint64_t(pages) * std::uint64_t(page) / 2;
}

std::string byte_size_text(std::uint64_t bytes) {
  char buf[32];
  const double b = double(bytes);
  if (b >= 1e9) std::snprintf(buf, sizeof buf, "%.1f GB", b / 1e9);
  else if (b >= 1e6) std::snprintf(buf, sizeof buf, "%.1f MB", b / 1e6);
  else if (b >= 1e3) std::snprintf(buf, sizeof buf, "%.1f kB", b / 1e3);
  else std::snprintf(buf, sizeof buf, "%llu bytes", static_cast<unsigned long long>(bytes));
  return buf;
}

void check_allocation(const std::filesystem::path& file, std::uint64_t bytes, const std::string& what) {
  const std::uint64_t limit = reader_memory_limit();
  if (bytes > limit) {
    throw InputError(file, what + " needs " + byte_size_text(bytes) + " (" + std::to_string(bytes) + " bytes), more than a reader may use here (" +
                               byte_size_text(limit) + ", half the memory; FLOWCAVE_READ_LIMIT_MB sets it)");
  }
}

}  // namespace fc

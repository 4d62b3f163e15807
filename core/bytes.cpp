#include "core/bytes.h"

#include <bit>

namespace fc {

static_assert(std::endian::native == std::endian::little,
              "flowcave's byte formats assume a little-endian host");

std::uint64_t checksum64(std::span<const std::byte> b) {
  constexpr std::uint64_t prime = 0x100000001b3ull;
  std::uint64_t h = 0xcbf29ce484222325ull;
  std::size_t i = 0;
  for (; i + 8 <= b.size(); i += 8) {
    std::uint64_t w;
    std::memcpy(&w, b.data() + i, 8);
    h = (h ^ w) * prime;
  }
  for (; i < b.size(); ++i) h = (h ^ std::uint64_t(b[i])) * prime;
  return h;
}

std::string ByteReader::string(const char* what) {
  const std::uint32_t n = u32(what);
  if (n > remaining()) {
    throw SerializationError("truncated data: " + std::string(what) + " claims " +
                             std::to_string(n) + " characters, only " +
                             std::to_string(remaining()) + " bytes left");
  }
  std::string s(n, '\0');
  bytes(s.data(), n, what);
  return s;
}

}  // namespace fc

#include "master/io/base64.h"

namespace fc {

namespace {
constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
int decode_char(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}
}  // namespace

std::string base64_encode(const void* data, std::size_t size) {
  const auto* b = static_cast<const std::uint8_t*>(data);
  std::string s;
  s.reserve((size + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= size; i += 3) {
    const std::uint32_t v = (b[i] << 16) | (b[i + 1] << 8) | b[i + 2];
    s += kAlphabet[v >> 18];
    s += kAlphabet[(v >> 12) & 63];
    s += kAlphabet[(v >> 6) & 63];
    s += kAlphabet[v & 63];
  }
  if (i < size) {
    const std::uint32_t v = (b[i] << 16) | (i + 1 < size ? b[i + 1] << 8 : 0);
    s += kAlphabet[v >> 18];
    s += kAlphabet[(v >> 12) & 63];
    s += i + 1 < size ? kAlphabet[(v >> 6) & 63] : '=';
    s += '=';
  }
  return s;
}

bool base64_decode(std::string_view text, std::vector<std::uint8_t>& out) {
  std::uint32_t acc = 0;
  int have = 0;  // characters in the current group
  for (char c : text) {
    if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
    if (c == '=') {
      // End of a group: emit what the characters so far hold.
      if (have == 2) out.push_back(std::uint8_t(acc >> 4));
      if (have == 3) {
        out.push_back(std::uint8_t(acc >> 10));
        out.push_back(std::uint8_t(acc >> 2));
      }
      acc = 0;
      have = 0;
      continue;
    }
    const int d = decode_char(c);
    if (d < 0) return false;
    acc = (acc << 6) | std::uint32_t(d);
    if (++have == 4) {
      out.push_back(std::uint8_t(acc >> 16));
      out.push_back(std::uint8_t(acc >> 8));
      out.push_back(std::uint8_t(acc));
      acc = 0;
      have = 0;
    }
  }
  if (have == 2) out.push_back(std::uint8_t(acc >> 4));
  if (have == 3) {
    out.push_back(std::uint8_t(acc >> 10));
    out.push_back(std::uint8_t(acc >> 2));
  }
  return have != 1;
}

}  // namespace fc

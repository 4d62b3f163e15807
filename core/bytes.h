#pragma once
// Little-endian byte streams with bounds checks, and the checksum used by every serialized
// object (cache files and broadcast packets).
#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace fc {

// Reverses the byte order (std::byteswap arrives with C++23).
inline std::uint16_t byte_swap(std::uint16_t v) { return __builtin_bswap16(v); }
inline std::uint32_t byte_swap(std::uint32_t v) { return __builtin_bswap32(v); }
inline std::uint64_t byte_swap(std::uint64_t v) { return __builtin_bswap64(v); }

// Thrown for a truncated, garbled or mismatched byte stream.
struct SerializationError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// 64-bit FNV-1a over 8-byte little-endian words, then the tail bytes: fast enough to check
// hundreds of MB per second, and identical on every platform.
std::uint64_t checksum64(std::span<const std::byte> bytes);

class ByteWriter {
 public:
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const std::byte*>(p);
    buf_.insert(buf_.end(), b, b + n);
  }
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes(&v, sizeof v);  // flowcave targets little-endian hosts only (checked in bytes.cpp)
  }
  void u32(std::uint32_t v) { pod(v); }
  void u64(std::uint64_t v) { pod(v); }
  void f32(float v) { pod(v); }
  void string(const std::string& s) {
    u32(std::uint32_t(s.size()));
    bytes(s.data(), s.size());
  }
  template <class T>
  void array(const std::vector<T>& v) {
    u64(v.size());
    if (!v.empty()) bytes(v.data(), v.size() * sizeof(T));
  }
  std::vector<std::byte>& buffer() { return buf_; }

 private:
  std::vector<std::byte> buf_;
};

class ByteReader {
 public:
  explicit ByteReader(std::span<const std::byte> b) : b_(b) {}
  void bytes(void* p, std::size_t n, const char* what) {
    if (n > b_.size() - pos_) {
      throw SerializationError("truncated data: " + std::string(what) + " needs " +
                               std::to_string(n) + " bytes at offset " + std::to_string(pos_) +
                               ", only " + std::to_string(b_.size() - pos_) + " left");
    }
    std::memcpy(p, b_.data() + pos_, n);
    pos_ += n;
  }
  template <class T>
  T pod(const char* what) {
    T v;
    bytes(&v, sizeof v, what);
    return v;
  }
  std::uint32_t u32(const char* what) { return pod<std::uint32_t>(what); }
  std::uint64_t u64(const char* what) { return pod<std::uint64_t>(what); }
  float f32(const char* what) { return pod<float>(what); }
  std::string string(const char* what);
  template <class T>
  std::vector<T> array(const char* what) {
    const std::uint64_t n = u64(what);
    if (n > (b_.size() - pos_) / sizeof(T)) {
      throw SerializationError("truncated data: " + std::string(what) + " claims " +
                               std::to_string(n) + " elements, more than the " +
                               std::to_string(b_.size() - pos_) + " bytes left");
    }
    std::vector<T> v(n);
    if (n) bytes(v.data(), n * sizeof(T), what);
    return v;
  }
  std::size_t remaining() const { return b_.size() - pos_; }

 private:
  std::span<const std::byte> b_;
  std::size_t pos_ = 0;
};

}  // namespace fc

#include "core/serialize.h"

#include <string>

namespace fc {
namespace {

constexpr char kFieldMagic[4] = {'F', 'C', 'V', 'F'};
constexpr char kLinesMagic[4] = {'F', 'C', 'L', 'S'};
constexpr std::size_t kHeaderSize = 4 + 4 + 8 + 8;

std::vector<std::byte> frame(const char (&magic)[4], std::vector<std::byte> payload) {
  ByteWriter w;
  w.buffer().reserve(kHeaderSize + payload.size());
  w.bytes(magic, 4);
  w.u32(kSerializationVersion);
  w.u64(payload.size());
  w.u64(checksum64(payload));
  w.bytes(payload.data(), payload.size());
  return std::move(w.buffer());
}

// Checks the header and returns the payload.
std::span<const std::byte> unframe(const char (&magic)[4], std::span<const std::byte> b,
                                   const char* what) {
  if (b.size() < kHeaderSize) {
    throw SerializationError(std::string(what) + ": " + std::to_string(b.size()) +
                             " bytes is shorter than the header");
  }
  ByteReader r(b);
  char m[4];
  r.bytes(m, 4, "magic");
  if (std::memcmp(m, magic, 4) != 0) {
    throw SerializationError(std::string(what) + ": wrong magic (not a " + what + " image)");
  }
  const std::uint32_t version = r.u32("version");
  if (version != kSerializationVersion) {
    throw SerializationError(std::string(what) + ": format version " + std::to_string(version) +
                             ", this build reads version " +
                             std::to_string(kSerializationVersion));
  }
  const std::uint64_t size = r.u64("payload size");
  const std::uint64_t sum = r.u64("checksum");
  if (size != b.size() - kHeaderSize) {
    throw SerializationError(std::string(what) + ": header says " + std::to_string(size) +
                             " payload bytes, got " + std::to_string(b.size() - kHeaderSize) +
                             " (truncated or padded)");
  }
  auto payload = b.subspan(kHeaderSize);
  if (checksum64(payload) != sum) {
    throw SerializationError(std::string(what) + ": checksum mismatch (data is corrupted)");
  }
  return payload;
}

void write_attributes(ByteWriter& w, const std::vector<Attribute>& list) {
  w.u32(std::uint32_t(list.size()));
  for (const Attribute& a : list) {
    w.string(a.name);
    w.f32(a.min);
    w.f32(a.max);
    w.array(a.values);
  }
}

std::vector<Attribute> read_attributes(ByteReader& r) {
  const std::uint32_t n = r.u32("attribute count");
  if (n > r.remaining()) throw SerializationError("attribute count " + std::to_string(n) + " is absurd");
  std::vector<Attribute> list(n);
  for (Attribute& a : list) {
    a.name = r.string("attribute name");
    a.min = r.f32("attribute min");
    a.max = r.f32("attribute max");
    a.values = r.array<float>("attribute values");
  }
  return list;
}

// Runs the object's validate(), reporting a failure as a SerializationError.
template <class T>
T validated(T object, const char* what) {
  try {
    validate(object);
  } catch (const std::invalid_argument& e) {
    throw SerializationError(std::string(what) + ": " + e.what());
  }
  return object;
}

void expect_end(const ByteReader& r, const char* what) {
  if (r.remaining() != 0) {
    throw SerializationError(std::string(what) + ": " + std::to_string(r.remaining()) +
                             " unexpected bytes after the payload");
  }
}

}  // namespace

std::vector<std::byte> serialize(const VectorField& f) {
  ByteWriter w;
  w.pod(f.dims);
  w.pod(f.origin);
  w.pod(f.spacing);
  w.array(f.samples);
  return frame(kFieldMagic, std::move(w.buffer()));
}

VectorField deserialize_vector_field(std::span<const std::byte> bytes) {
  ByteReader r(unframe(kFieldMagic, bytes, "vector field"));
  VectorField f;
  f.dims = r.pod<glm::ivec3>("dims");
  f.origin = r.pod<glm::vec3>("origin");
  f.spacing = r.pod<glm::vec3>("spacing");
  f.samples = r.array<glm::vec3>("samples");
  expect_end(r, "vector field");
  return validated(std::move(f), "vector field");
}

std::vector<std::byte> serialize(const LineSet& s) {
  ByteWriter w;
  w.array(s.positions);
  w.array(s.offsets);
  w.array(s.normals);
  write_attributes(w, s.vertex_attributes);
  write_attributes(w, s.line_attributes);
  return frame(kLinesMagic, std::move(w.buffer()));
}

LineSet deserialize_line_set(std::span<const std::byte> bytes) {
  ByteReader r(unframe(kLinesMagic, bytes, "line set"));
  LineSet s;
  s.positions = r.array<glm::vec3>("positions");
  s.offsets = r.array<std::uint32_t>("offsets");
  s.normals = r.array<glm::vec3>("normals");
  s.vertex_attributes = read_attributes(r);
  s.line_attributes = read_attributes(r);
  expect_end(r, "line set");
  return validated(std::move(s), "line set");
}

}  // namespace fc

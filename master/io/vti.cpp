#include "master/io/vti.h"

#include <algorithm>
#include <bit>

#include "core/bytes.h"
#include <charconv>
#include <cmath>
#include <cstring>
#include <memory>
#include <sstream>
#include <vector>

#include <pugixml.hpp>
#include <zlib.h>

#include "master/io/base64.h"
#include "master/io/field_samples.h"
#include "master/io/file_bytes.h"
#include "master/io/input_error.h"
#include "master/io/read_limits.h"

namespace fc {
namespace {

// zlib's deflate expands at most 1032-fold (RFC 1951's longest match per bit), so a block
// that claims more is a lie, refused before anything is allocated.
constexpr std::uint64_t kMaxDeflateRatio = 1032;

struct Context {
  std::filesystem::path path;
  std::string_view text;  // the whole file, for line numbers
  bool big_endian = false;
  bool header64 = false;
  bool zlib = false;
  std::string_view appended;  // bytes (raw) or characters (base64) after the '_' marker
  bool appended_base64 = false;
  std::vector<std::size_t> appended_offsets;  // sorted, to find where a base64 array ends

  std::size_t line_of(std::ptrdiff_t offset) const {
    if (offset < 0) return 0;
    return std::size_t(std::count(text.begin(), text.begin() + std::min<std::ptrdiff_t>(offset, std::ptrdiff_t(text.size())), '\n')) + 1;
  }
  [[noreturn]] void fail(const pugi::xml_node& n, const std::string& msg) const {
    const std::size_t line = line_of(n.offset_debug());
    if (line) throw InputError(path, line, msg);
    throw InputError(path, msg);
  }
};

template <class T>
bool parse_list(const char* s, T* out, int n) {
  std::string_view v(s ? s : "");
  for (int i = 0; i < n; ++i) {
    while (!v.empty() && std::isspace(static_cast<unsigned char>(v.front()))) v.remove_prefix(1);
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), out[i]);
    if (ec != std::errc()) return false;
    v.remove_prefix(std::size_t(end - v.data()));
  }
  while (!v.empty() && std::isspace(static_cast<unsigned char>(v.front()))) v.remove_prefix(1);
  return v.empty();
}

std::size_t scalar_size(const std::string& type) {
  if (type == "Float32" || type == "Int32" || type == "UInt32") return 4;
  if (type == "Float64" || type == "Int64" || type == "UInt64") return 8;
  if (type == "Int16" || type == "UInt16") return 2;
  if (type == "Int8" || type == "UInt8") return 1;
  return 0;
}

std::uint64_t read_uint(const std::uint8_t* p, bool is64, bool big) {
  if (is64) {
    std::uint64_t v;
    std::memcpy(&v, p, 8);
    return big ? byte_swap(v) : v;
  }
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return big ? byte_swap(v) : v;
}

double read_scalar(const std::uint8_t* p, const std::string& type, bool big) {
  std::uint8_t b[8];
  const std::size_t n = scalar_size(type);
  std::memcpy(b, p, n);
  if (big) std::reverse(b, b + n);
  if (type == "Float32") { float v; std::memcpy(&v, b, 4); return v; }
  if (type == "Float64") { double v; std::memcpy(&v, b, 8); return v; }
  if (type == "Int32") { std::int32_t v; std::memcpy(&v, b, 4); return v; }
  if (type == "UInt32") { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
  if (type == "Int64") { std::int64_t v; std::memcpy(&v, b, 8); return double(v); }
  if (type == "UInt64") { std::uint64_t v; std::memcpy(&v, b, 8); return double(v); }
  if (type == "Int16") { std::int16_t v; std::memcpy(&v, b, 2); return v; }
  if (type == "UInt16") { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
  if (type == "Int8") return double(std::int8_t(b[0]));
  return double(b[0]);
}

// Header + payload bytes of one binary array -> the uncompressed payload.
std::vector<std::uint8_t> unpack(const Context& c, const pugi::xml_node& n, const std::string& name,
                                 const std::uint8_t* p, std::size_t size, std::size_t expected) {
  auto check_size = [&](std::uint64_t declared) {
    if (declared != expected) {
      c.fail(n, "array '" + name + "': header declares " + std::to_string(declared) + " bytes, the extent needs " +
                    std::to_string(expected));
    }
  };
  const std::size_t w = c.header64 ? 8 : 4;
  auto need = [&](std::size_t bytes, const char* what) {
    if (bytes > size) {
      c.fail(n, "array '" + name + "': data is truncated (" + what + " needs " + std::to_string(bytes) + " bytes, have " + std::to_string(size) + ")");
    }
  };
  std::vector<std::uint8_t> out;
  if (!c.zlib) {
    need(w, "the size header");
    const std::uint64_t bytes = read_uint(p, c.header64, c.big_endian);
    check_size(bytes);
    need(w + bytes, "the declared size");
    out.assign(p + w, p + w + bytes);
    return out;
  }
  need(3 * w, "the compression header");
  const std::uint64_t blocks = read_uint(p, c.header64, c.big_endian);
  const std::uint64_t block_size = read_uint(p + w, c.header64, c.big_endian);
  const std::uint64_t last_size = read_uint(p + 2 * w, c.header64, c.big_endian);
  if (blocks > size / w) c.fail(n, "array '" + name + "': compression header claims " + std::to_string(blocks) + " blocks");
  need((3 + blocks) * w, "the block sizes");
  if (blocks > 0 && block_size == 0) c.fail(n, "array '" + name + "': compression header has block size 0");
  if (blocks > 0 && (blocks - 1) > expected / block_size) check_size(blocks * block_size);  // overflow-safe reject
  if (blocks > 0 && last_size > block_size) c.fail(n, "array '" + name + "': compression header's last block (" + std::to_string(last_size) +
                                                       " bytes) is larger than its block size (" + std::to_string(block_size) + ")");
  const std::uint64_t total = blocks == 0 ? 0 : (blocks - 1) * block_size + (last_size ? last_size : block_size);
  check_size(total);
  // The compressed blocks must be there, and able to hold what they claim, before the
  // uncompressed array is allocated.
  std::uint64_t compressed = 0;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const std::uint64_t csize = read_uint(p + (3 + b) * w, c.header64, c.big_endian);
    if (csize > size) {
      c.fail(n, "array '" + name + "': compressed block " + std::to_string(b) + " claims " + std::to_string(csize) + " bytes, the data has " +
                    std::to_string(size));
    }
    compressed += csize;
  }
  need((3 + blocks) * w + compressed, "the compressed blocks");
  if (total > compressed * kMaxDeflateRatio + 64 * blocks) {
    c.fail(n, "array '" + name + "': " + std::to_string(compressed) + " compressed bytes cannot hold the " + std::to_string(total) +
                  " bytes the header claims (zlib expands at most " + std::to_string(kMaxDeflateRatio) + "-fold)");
  }
  check_allocation(c.path, total, "array '" + name + "'");
  out.resize(total);
  std::size_t in_at = (3 + blocks) * w, out_at = 0;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const std::uint64_t csize = read_uint(p + (3 + b) * w, c.header64, c.big_endian);
    need(in_at + csize, "a compressed block");
    uLongf expect = uLongf(b + 1 == blocks && last_size ? last_size : block_size);
    uLongf got = expect;
    if (uncompress(out.data() + out_at, &got, p + in_at, uLong(csize)) != Z_OK || got != expect) {
      c.fail(n, "array '" + name + "': zlib block " + std::to_string(b) + " is corrupt");
    }
    in_at += csize;
    out_at += got;
  }
  return out;
}

struct ArrayData {
  std::string name;
  int components = 1;
  std::vector<double> values;
};

ArrayData read_array(const Context& c, const pugi::xml_node& n, std::size_t tuples) {
  ArrayData a;
  a.name = n.attribute("Name").as_string();
  a.components = n.attribute("NumberOfComponents").as_int(1);
  const std::string type = n.attribute("type").as_string();
  const std::string format = n.attribute("format").as_string();
  const std::size_t ss = scalar_size(type);
  if (ss == 0) c.fail(n, "array '" + a.name + "': unsupported type '" + type + "'");
  if (a.components < 1 || a.components > 16) c.fail(n, "array '" + a.name + "': NumberOfComponents " + std::to_string(a.components));
  const std::size_t count = tuples * std::size_t(a.components);
  check_allocation(c.path, std::uint64_t(count) * sizeof(double), "array '" + a.name + "'");
  if (format == "ascii") {
    std::string_view v(n.child_value());
    a.values.reserve(std::min(count, v.size() / 2 + 1));  // each value takes at least two characters
    while (true) {
      while (!v.empty() && std::isspace(static_cast<unsigned char>(v.front()))) v.remove_prefix(1);
      if (v.empty()) break;
      std::size_t len = 0;
      while (len < v.size() && !std::isspace(static_cast<unsigned char>(v[len]))) ++len;
      double x;
      const auto [end, ec] = std::from_chars(v.data(), v.data() + len, x);
      if (ec != std::errc() || end != v.data() + len) {
        c.fail(n, "array '" + a.name + "': '" + std::string(v.substr(0, std::min<std::size_t>(len, 40))) + "' is not a number");
      }
      a.values.push_back(x);
      v.remove_prefix(len);
    }
  } else {
    std::vector<std::uint8_t> raw;
    if (format == "binary") {
      if (!base64_decode(n.child_value(), raw)) c.fail(n, "array '" + a.name + "': invalid base64 data");
    } else if (format == "appended") {
      if (c.appended.data() == nullptr) c.fail(n, "array '" + a.name + "' is appended but the file has no AppendedData");
      const auto off_attr = n.attribute("offset");
      std::size_t off = 0;
      if (!off_attr || !parse_list(off_attr.value(), &off, 1)) c.fail(n, "array '" + a.name + "': missing or bad offset");
      if (off > c.appended.size()) c.fail(n, "array '" + a.name + "': offset " + std::to_string(off) + " lies beyond the appended data");
      if (c.appended_base64) {
        const auto next = std::upper_bound(c.appended_offsets.begin(), c.appended_offsets.end(), off);
        const std::size_t end = next == c.appended_offsets.end() ? c.appended.size() : *next;
        if (!base64_decode(c.appended.substr(off, end - off), raw)) c.fail(n, "array '" + a.name + "': invalid base64 data");
      } else {
        const auto* p = reinterpret_cast<const std::uint8_t*>(c.appended.data()) + off;
        raw.assign(p, p + (c.appended.size() - off));
      }
    } else {
      c.fail(n, "array '" + a.name + "': unknown format '" + format + "'");
    }
    const std::vector<std::uint8_t> bytes = unpack(c, n, a.name, raw.data(), raw.size(), count * ss);
    if (bytes.size() % ss) c.fail(n, "array '" + a.name + "': " + std::to_string(bytes.size()) + " bytes is not a whole number of " + type);
    a.values.resize(bytes.size() / ss);
    for (std::size_t i = 0; i < a.values.size(); ++i) a.values[i] = read_scalar(bytes.data() + i * ss, type, c.big_endian);
  }
  if (a.values.size() != count) {
    c.fail(n, "array '" + a.name + "' has " + std::to_string(a.values.size()) + " values, the extent needs " +
                  std::to_string(tuples) + " tuples x " + std::to_string(a.components) + " = " + std::to_string(count));
  }
  return a;
}

}  // namespace

namespace {

// A file's header, grid and piece, parsed; its arrays are read when asked for. Held where it
// was made (Context views its text).
struct VtiDocument {
  std::string text;
  Context c;
  pugi::xml_document doc;
  pugi::xml_node piece;
  VectorField grid;  // dims, origin and spacing; no samples
};

std::unique_ptr<VtiDocument> open_vti(const std::filesystem::path& path) {
  auto out = std::make_unique<VtiDocument>();
  out->text = read_file(path);
  const std::string& text = out->text;
  Context& c = out->c;
  c.path = path;
  c.text = text;
  // Appended raw data is not XML: parse only what precedes it.
  std::string xml;
  const std::size_t app = text.find("<AppendedData");
  if (app != std::string::npos) {
    const std::size_t gt = text.find('>', app);
    const std::size_t mark = gt == std::string::npos ? gt : text.find('_', gt);
    if (mark == std::string::npos) throw InputError(path, c.line_of(std::ptrdiff_t(app)), "AppendedData has no '_' marker");
    const std::string head = text.substr(app, gt - app);
    c.appended_base64 = head.find("\"base64\"") != std::string::npos;
    std::size_t end = text.rfind("</AppendedData>");
    if (end == std::string::npos || end < mark) end = text.size();
    std::string_view data = std::string_view(text).substr(mark + 1, end - mark - 1);
    if (c.appended_base64) {
      while (!data.empty() && std::isspace(static_cast<unsigned char>(data.back()))) data.remove_suffix(1);
    }
    c.appended = data;
    xml = text.substr(0, app) + "</VTKFile>";
  } else {
    xml = text;
  }
  pugi::xml_document& doc = out->doc;
  const pugi::xml_parse_result r = doc.load_buffer(xml.data(), xml.size());
  if (!r) throw InputError(path, c.line_of(r.offset), std::string("XML error: ") + r.description());
  const pugi::xml_node file = doc.child("VTKFile");
  if (!file) throw InputError(path, "no <VTKFile> element: not a VTK XML file");
  if (std::string(file.attribute("type").as_string()) != "ImageData") {
    c.fail(file, std::string("VTKFile type is '") + file.attribute("type").as_string() + "', expected ImageData");
  }
  const std::string order = file.attribute("byte_order").as_string("LittleEndian");
  if (order != "LittleEndian" && order != "BigEndian") c.fail(file, "unknown byte_order '" + order + "'");
  c.big_endian = order == "BigEndian";
  const std::string header = file.attribute("header_type").as_string("UInt32");
  if (header != "UInt32" && header != "UInt64") c.fail(file, "unknown header_type '" + header + "'");
  c.header64 = header == "UInt64";
  const std::string comp = file.attribute("compressor").as_string("");
  if (!comp.empty() && comp != "vtkZLibDataCompressor") c.fail(file, "unsupported compressor '" + comp + "' (flowcave reads zlib)");
  c.zlib = !comp.empty();

  const pugi::xml_node image = file.child("ImageData");
  if (!image) c.fail(file, "no <ImageData> element");
  int whole[6];
  if (!parse_list(image.attribute("WholeExtent").value(), whole, 6)) c.fail(image, "WholeExtent must be six integers");
  VectorField& f = out->grid;
  float origin[3] = {0, 0, 0}, spacing[3] = {1, 1, 1};
  if (image.attribute("Origin") && !parse_list(image.attribute("Origin").value(), origin, 3)) c.fail(image, "Origin must be three numbers");
  if (image.attribute("Spacing") && !parse_list(image.attribute("Spacing").value(), spacing, 3)) c.fail(image, "Spacing must be three numbers");
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(origin[k])) c.fail(image, "Origin must be finite");
    if (!std::isfinite(spacing[k])) c.fail(image, "Spacing must be finite");
  }
  if (image.attribute("Direction")) {
    float d[9];
    if (!parse_list(image.attribute("Direction").value(), d, 9)) c.fail(image, "Direction must be nine numbers");
    for (int i = 0; i < 9; ++i)
      if (d[i] != (i % 4 == 0 ? 1.f : 0.f)) c.fail(image, "a rotated grid (Direction not identity) is not supported");
  }
  std::int64_t d[3];  // in 64 bits: an extent near INT_MAX must not overflow
  for (int k = 0; k < 3; ++k) {
    d[k] = std::int64_t(whole[2 * k + 1]) - std::int64_t(whole[2 * k]) + 1;
    if (!(spacing[k] > 0)) c.fail(image, "Spacing must be positive");
    f.spacing[k] = spacing[k];
    f.origin[k] = origin[k] + float(whole[2 * k]) * spacing[k];
    if (!std::isfinite(f.origin[k])) c.fail(image, "Origin + WholeExtent * Spacing is not finite");
  }
  const std::string extent_text = std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" + std::to_string(d[2]);
  if (d[0] < 2 || d[1] < 2 || d[2] < 2) c.fail(image, "extent gives " + extent_text + " samples; a vector field needs at least 2 along each axis");
  const std::optional<std::uint64_t> samples = checked_product({std::uint64_t(d[0]), std::uint64_t(d[1]), std::uint64_t(d[2])});
  if (!samples || *samples > kMaxFieldSamples) {
    c.fail(image, "extent " + extent_text + " is absurdly large (" + (samples ? std::to_string(*samples) : std::string("over 2^64")) +
                      " samples; at most " + std::to_string(kMaxFieldSamples) + ")");
  }
  for (int k = 0; k < 3; ++k) f.dims[k] = int(d[k]);

  const auto pieces = image.children("Piece");
  const std::size_t piece_count = std::size_t(std::distance(pieces.begin(), pieces.end()));
  if (piece_count != 1) c.fail(image, "has " + std::to_string(piece_count) + " pieces; flowcave reads single-piece files");
  const pugi::xml_node piece = out->piece = image.child("Piece");
  int ext[6];
  if (!parse_list(piece.attribute("Extent").value(), ext, 6)) c.fail(piece, "Extent must be six integers");
  for (int k = 0; k < 6; ++k)
    if (ext[k] != whole[k]) c.fail(piece, "piece extent differs from WholeExtent (partial pieces are not supported)");

  for (pugi::xpath_node x : doc.select_nodes("//DataArray[@format='appended']")) {
    std::size_t off = 0;
    if (parse_list(x.node().attribute("offset").value(), &off, 1)) c.appended_offsets.push_back(off);
  }
  std::sort(c.appended_offsets.begin(), c.appended_offsets.end());
  return out;
}

}  // namespace

VectorField read_vti(const std::filesystem::path& path, const FieldReadOptions& options, std::vector<std::string>* notes) {
  const std::unique_ptr<VtiDocument> d = open_vti(path);
  const Context& c = d->c;
  const pugi::xml_node piece = d->piece;
  VectorField f = d->grid;
  // The named array, else the active vectors, else the first with 3 components; in the
  // point data, else (averaged to the points) in the cell data.
  auto choose = [&](const pugi::xml_node& data, const char* active_attribute, std::string& found) {
    pugi::xml_node pick;
    const std::string active = data.attribute(active_attribute).as_string("");
    for (pugi::xml_node a : data.children("DataArray")) {
      const std::string name = a.attribute("Name").as_string();
      found += (found.empty() ? "" : ", ") + name + "(" + std::to_string(a.attribute("NumberOfComponents").as_int(1)) + ")";
      if (pick) continue;
      if (!options.array.empty() ? name == options.array : (!active.empty() && name == active)) pick = a;
    }
    if (!pick && options.array.empty()) {
      for (pugi::xml_node a : data.children("DataArray"))
        if (a.attribute("NumberOfComponents").as_int(1) == 3) { pick = a; break; }
    }
    return pick;
  };
  const pugi::xml_node pd = piece.child("PointData"), cd = piece.child("CellData");
  std::string found, cell_found;
  pugi::xml_node pick = choose(pd, "Vectors", found);
  const pugi::xml_node cell_pick = pick ? pugi::xml_node() : choose(cd, "Vectors", cell_found);
  if (!pick && !cell_pick) {
    const std::string cells = cell_found.empty() ? "" : "; cell arrays: " + cell_found;
    const std::string list = (found.empty() ? std::string("no point arrays") : found) + cells;
    c.fail(pd ? pd : piece, options.array.empty() ? "no 3-component point array (found: " + list + ")"
                                                  : "no point array named '" + options.array + "' (found: " + list + ")");
  }
  const pugi::xml_node chosen = pick ? pick : cell_pick;
  if (chosen.attribute("NumberOfComponents").as_int(1) != 3) {
    c.fail(chosen, std::string("array '") + chosen.attribute("Name").as_string() + "' has " +
                       std::to_string(chosen.attribute("NumberOfComponents").as_int(1)) + " components, a vector field needs 3");
  }
  const std::size_t tuples = pick ? sample_count(f.dims) : sample_count(f.dims - 1);
  const ArrayData a = read_array(c, chosen, tuples);
  std::vector<glm::vec3> values(tuples);
  for (std::size_t i = 0; i < tuples; ++i) values[i] = glm::vec3(float(a.values[3 * i]), float(a.values[3 * i + 1]), float(a.values[3 * i + 2]));
  const std::size_t line = c.line_of(chosen.offset_debug());
  if (pick) {
    f.samples = std::move(values);
  } else {
    for (const glm::vec3& v : values)  // an infinite cell is an error, as a point would be
      if (std::isinf(v.x) || std::isinf(v.y) || std::isinf(v.z)) c.fail(chosen, "array '" + a.name + "' has an infinite value");
    f.samples = cell_to_point_average(f.dims, values);
    if (notes) notes->push_back("cell array '" + a.name + "' converted to point data (each point the mean of the cells around it)");
  }
  check_samples(path, line, a.name, f, options);
  return f;
}

std::vector<float> read_vti_point_scalar(const std::filesystem::path& path, const std::string& name) {
  const std::unique_ptr<VtiDocument> d = open_vti(path);
  const pugi::xml_node pd = d->piece.child("PointData");
  pugi::xml_node pick;
  std::string found;
  for (pugi::xml_node a : pd.children("DataArray")) {
    const std::string n = a.attribute("Name").as_string();
    found += (found.empty() ? "" : ", ") + n + "(" + std::to_string(a.attribute("NumberOfComponents").as_int(1)) + ")";
    if (n == name && !pick) pick = a;
  }
  if (!pick) d->c.fail(pd ? pd : d->piece, "no point array named '" + name + "' (found: " + (found.empty() ? "no point arrays" : found) + ")");
  if (const int k = pick.attribute("NumberOfComponents").as_int(1); k != 1)
    d->c.fail(pick, "array '" + name + "' has " + std::to_string(k) + " components; a scalar has 1");
  const ArrayData a = read_array(d->c, pick, sample_count(d->grid.dims));
  std::vector<float> out(a.values.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = float(a.values[i]);
    if (std::isinf(out[i])) d->c.fail(pick, "array '" + name + "' has an infinite value at tuple " + std::to_string(i));
  }
  return out;
}

namespace {

void put_uint(std::string& out, std::uint64_t v, bool is64) {
  if (is64) out.append(reinterpret_cast<const char*>(&v), 8);
  else {
    const std::uint32_t u = std::uint32_t(v);
    out.append(reinterpret_cast<const char*>(&u), 4);
  }
}

// The header and payload of one binary array, as VTK lays them out.
void pack(const std::uint8_t* data, std::size_t size, const VtiWriteOptions& o, std::string& header, std::string& payload) {
  if (!o.zlib) {
    put_uint(header, size, o.header64);
    payload.assign(reinterpret_cast<const char*>(data), size);
    return;
  }
  const std::size_t blocks = (size + o.block_size - 1) / o.block_size;
  const std::size_t last = size - (blocks ? (blocks - 1) * o.block_size : 0);
  put_uint(header, blocks, o.header64);
  put_uint(header, o.block_size, o.header64);
  put_uint(header, last == o.block_size ? 0 : last, o.header64);
  std::vector<std::uint8_t> buf(compressBound(uLong(o.block_size)));
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t n = b + 1 == blocks ? last : o.block_size;
    uLongf out_size = uLongf(buf.size());
    if (compress2(buf.data(), &out_size, data + b * o.block_size, uLong(n), Z_DEFAULT_COMPRESSION) != Z_OK) {
      throw std::runtime_error("zlib compression failed");
    }
    put_uint(header, out_size, o.header64);
    payload.append(reinterpret_cast<const char*>(buf.data()), out_size);
  }
}

}  // namespace

void write_vti_arrays(const std::filesystem::path& path, const VtiGrid& g, const std::vector<VtiArray>& arrays, const VtiWriteOptions& o) {
  const bool compressed = o.zlib && o.format != VtiFormat::Ascii;
  const std::size_t samples = std::size_t(g.dims.x) * std::size_t(g.dims.y) * std::size_t(g.dims.z);
  auto type_size = [](VtiType t) { return t == VtiType::Float32 ? 4 : t == VtiType::UInt16 ? 2 : 1; };
  auto type_name = [](VtiType t) { return t == VtiType::Float32 ? "Float32" : t == VtiType::UInt16 ? "UInt16" : "UInt8"; };
  std::vector<std::string> headers(arrays.size()), payloads(arrays.size());
  for (std::size_t k = 0; k < arrays.size(); ++k) {
    const VtiArray& a = arrays[k];
    if (a.bytes != samples * std::size_t(a.components) * std::size_t(type_size(a.type)))
      throw std::logic_error("write_vti: array '" + a.name + "' does not hold one tuple per sample");
    if (o.format != VtiFormat::Ascii) pack(static_cast<const std::uint8_t*>(a.data), a.bytes, VtiWriteOptions{o.format, compressed, o.header64, o.block_size, a.name}, headers[k], payloads[k]);
  }
  write_file_atomic(path, [&](std::ostream& out) {
    char buf[32];
    auto num = [&](float v) { return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr); };
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\""
        << (o.header64 ? "UInt64" : "UInt32") << "\"" << (compressed ? " compressor=\"vtkZLibDataCompressor\"" : "") << ">\n";
    const std::string extent = "0 " + std::to_string(g.dims.x - 1) + " 0 " + std::to_string(g.dims.y - 1) + " 0 " + std::to_string(g.dims.z - 1);
    out << "  <ImageData WholeExtent=\"" << extent << "\" Origin=\"" << num(g.origin.x) << " " << num(g.origin.y) << " "
        << num(g.origin.z) << "\" Spacing=\"" << num(g.spacing.x) << " " << num(g.spacing.y) << " " << num(g.spacing.z) << "\">\n";
    out << "    <Piece Extent=\"" << extent << "\">\n      <PointData";
    for (const VtiArray& a : arrays)
      if (a.components == 3) {
        out << " Vectors=\"" << a.name << "\"";
        break;
      }
    out << ">\n";
    std::size_t offset = 0;
    for (std::size_t k = 0; k < arrays.size(); ++k) {
      const VtiArray& a = arrays[k];
      out << "        <DataArray type=\"" << type_name(a.type) << "\" Name=\"" << a.name << "\" NumberOfComponents=\"" << a.components << "\" format=\""
          << (o.format == VtiFormat::Ascii ? "ascii" : o.format == VtiFormat::Binary ? "binary" : "appended") << "\"";
      if (o.format == VtiFormat::Appended) out << " offset=\"" << offset << "\"";
      out << ">";
      offset += headers[k].size() + payloads[k].size();
      if (o.format == VtiFormat::Ascii) {
        out << "\n";
        const std::size_t values = samples * std::size_t(a.components);
        for (std::size_t i = 0; i < values; ++i) {
          if (a.type == VtiType::Float32) out << num(static_cast<const float*>(a.data)[i]);
          else if (a.type == VtiType::UInt16) out << static_cast<const std::uint16_t*>(a.data)[i];
          else out << unsigned(static_cast<const std::uint8_t*>(a.data)[i]);
          out << ((i + 1) % std::size_t(a.components) ? " " : "\n");
        }
      } else if (o.format == VtiFormat::Binary) {
        // VTK encodes a compressed array's header and blocks as two base64 streams; the
        // uncompressed one as one stream.
        if (compressed) out << "\n" << base64_encode(headers[k].data(), headers[k].size()) << base64_encode(payloads[k].data(), payloads[k].size()) << "\n";
        else {
          const std::string all = headers[k] + payloads[k];
          out << "\n" << base64_encode(all.data(), all.size()) << "\n";
        }
      }
      out << "        </DataArray>\n";
    }
    out << "      </PointData>\n    </Piece>\n  </ImageData>\n";
    if (o.format == VtiFormat::Appended) {
      out << "  <AppendedData encoding=\"raw\">\n   _";
      for (std::size_t k = 0; k < arrays.size(); ++k) {
        out.write(headers[k].data(), std::streamsize(headers[k].size()));
        out.write(payloads[k].data(), std::streamsize(payloads[k].size()));
      }
      out << "\n  </AppendedData>\n";
    }
    out << "</VTKFile>\n";
  });
}

void write_vti(const std::filesystem::path& path, const VectorField& f, const VtiWriteOptions& o) {
  validate(f);
  write_vti_arrays(path, VtiGrid{f.dims, f.origin, f.spacing},
                   {VtiArray{o.array_name, VtiType::Float32, 3, f.samples.data(), f.samples.size() * sizeof(glm::vec3)}}, o);
}

}  // namespace fc

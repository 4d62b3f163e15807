#include "master/io/vtk_legacy.h"

#include <algorithm>
#include <bit>

#include "core/bytes.h"
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>
#include <sstream>
#include <vector>

#include "core/mesh.h"
#include "master/io/field_samples.h"
#include "master/io/file_bytes.h"
#include "master/io/read_limits.h"
#include "master/io/text_cursor.h"

namespace fc {
namespace {

constexpr std::size_t kMaxSamples = kMaxFieldSamples;  // per array: larger ones are absurd here

struct LegacyArray {
  LegacyArray(std::string n, std::string k, int c = 1) : name(std::move(n)), kind(std::move(k)), components(c) {}
  std::string name;
  std::string kind;  // SCALARS, VECTORS, NORMALS, FIELD, ...
  int components = 1;
  std::vector<float> values;  // tuples * components
  std::size_t line = 0;
};

struct Header {
  int major = 3, minor = 0;
  bool binary = false;
  std::string dataset;
};

std::vector<std::string> split(std::string_view line) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t b = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > b) out.emplace_back(line.substr(b, i - b));
  }
  return out;
}

std::string upper(std::string s) {
  for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// The next non-blank line, split into tokens; empty at end of file.
std::vector<std::string> keyword_line(TextCursor& c) {
  while (!c.at_end()) {
    auto t = split(c.rest_of_line());
    if (!t.empty()) return t;
  }
  return {};
}

Header read_header(TextCursor& c) {
  Header h;
  const std::string_view magic = c.rest_of_line();
  const std::string_view prefix = "# vtk DataFile Version";
  if (magic.substr(0, prefix.size()) != prefix) {
    throw InputError(c.file(), 1, "not a VTK legacy file: the first line must start with '# vtk DataFile Version'");
  }
  const std::string ver(magic.substr(prefix.size()));
  if (std::sscanf(ver.c_str(), " %d.%d", &h.major, &h.minor) < 1) c.fail("unreadable version '" + ver + "'");
  c.rest_of_line();  // title
  const auto enc = keyword_line(c);
  if (enc.empty()) c.fail("missing ASCII or BINARY");
  const std::string e = upper(enc[0]);
  if (e == "BINARY") h.binary = true;
  else if (e != "ASCII") c.fail("expected ASCII or BINARY, got '" + enc[0] + "'");
  const auto ds = keyword_line(c);
  if (ds.size() < 2 || upper(ds[0]) != "DATASET") c.fail("expected 'DATASET <type>'");
  h.dataset = upper(ds[1]);
  return h;
}

std::size_t type_size(const std::string& type) {
  static const std::pair<const char*, std::size_t> sizes[] = {
      {"unsigned_char", 1}, {"char", 1}, {"unsigned_short", 2}, {"short", 2},
      {"unsigned_int", 4}, {"int", 4}, {"unsigned_long", 8}, {"long", 8},
      {"float", 4}, {"double", 8}, {"vtkidtype", 4}, {"vtktypeint64", 8},
      {"vtktypeuint64", 8}, {"vtktypeint32", 4}, {"vtktypeuint32", 4}};
  std::string t = type;
  for (char& ch : t) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  for (const auto& [n, s] : sizes)
    if (t == n) return s;
  return 0;
}

template <class T>
double load_be(const char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  if constexpr (sizeof(T) > 1) {
    using U = std::conditional_t<sizeof(T) == 2, std::uint16_t, std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>>;
    U u;
    std::memcpy(&u, &v, sizeof u);
    u = byte_swap(u);
    std::memcpy(&v, &u, sizeof u);
  }
  return double(v);
}

// Reads `count` values of `type` at the cursor into `out` (converted to double).
void read_values(TextCursor& c, bool binary, const std::string& type, std::size_t count,
                 std::vector<double>& out, const char* what) {
  const std::size_t size = type_size(type);
  if (size == 0) c.fail("unsupported data type '" + type + "' for " + what);
  out.resize(0);
  if (binary) {
    if (count > c.remaining() / size) {
      c.fail(std::string("file is truncated: ") + what + " declares " + std::to_string(count) + " " + type +
             " values (" + std::to_string(count * size) + " bytes), only " + std::to_string(c.remaining()) + " left");
    }
    const std::string_view b = c.raw(count * size, what);
    check_allocation(c.file(), std::uint64_t(count) * sizeof(double), what);  // held as doubles: up to 8x the file's bytes
    out.resize(count);
    std::string t = type;
    for (char& ch : t) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    for (std::size_t i = 0; i < count; ++i) {
      const char* p = b.data() + i * size;
      if (t == "float") out[i] = load_be<float>(p);
      else if (t == "double") out[i] = load_be<double>(p);
      else if (t == "unsigned_char") out[i] = load_be<std::uint8_t>(p);
      else if (t == "char") out[i] = load_be<std::int8_t>(p);
      else if (t == "unsigned_short") out[i] = load_be<std::uint16_t>(p);
      else if (t == "short") out[i] = load_be<std::int16_t>(p);
      else if (t == "unsigned_int" || t == "vtktypeuint32") out[i] = load_be<std::uint32_t>(p);
      else if (t == "int" || t == "vtkidtype" || t == "vtktypeint32") out[i] = load_be<std::int32_t>(p);
      else if (t == "unsigned_long" || t == "vtktypeuint64") out[i] = load_be<std::uint64_t>(p);
      else out[i] = load_be<std::int64_t>(p);
    }
  } else {
    if (count > c.remaining() / 2 + 1) {
      c.fail(std::string("file is truncated: ") + what + " declares " + std::to_string(count) +
             " values, the file has only " + std::to_string(c.remaining()) + " bytes left");
    }
    check_allocation(c.file(), std::uint64_t(count) * sizeof(double), what);
    out.resize(count);
    for (std::size_t i = 0; i < count; ++i) out[i] = c.number<double>(what);
  }
}

std::size_t parse_count(TextCursor& c, const std::string& s, const char* what) {
  std::size_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) c.fail(std::string("expected ") + what + ", got '" + s + "'");
  return v;
}

// METADATA blocks (VTK >= 8) end at the next blank line.
void skip_metadata(TextCursor& c) {
  for (;;) {
    if (c.remaining() == 0) return;
    const std::string_view l = c.rest_of_line();
    if (l.find_first_not_of(" \t\r") == std::string_view::npos) return;
  }
}

// One POINT_DATA or CELL_DATA block of `tuples` tuples. Stops before the next block keyword
// (returned) or at the end of the file (empty).
std::string read_attribute_block(TextCursor& c, bool binary, std::size_t tuples, std::vector<LegacyArray>& out) {
  std::vector<double> tmp;
  for (;;) {
    const std::size_t line = c.line();
    const auto t = keyword_line(c);
    if (t.empty()) return {};
    const std::string kw = upper(t[0]);
    if (kw == "POINT_DATA" || kw == "CELL_DATA") {
      if (t.size() < 2) c.fail(kw + " needs a count");
      return kw + " " + t[1];
    }
    if (kw == "METADATA") {
      skip_metadata(c);
      continue;
    }
    auto read_array = [&](LegacyArray a, const std::string& type) {
      a.line = line;
      if (tuples > 0 && std::size_t(a.components) > kMaxSamples / tuples) c.fail("array '" + a.name + "' is absurdly large");
      read_values(c, binary, type, tuples * std::size_t(a.components), tmp, a.name.c_str());
      a.values.assign(tmp.begin(), tmp.end());
      out.push_back(std::move(a));
    };
    if (kw == "SCALARS") {
      if (t.size() < 3) c.fail("SCALARS needs a name and a data type");
      LegacyArray a{t[1], kw};
      a.components = t.size() >= 4 ? int(parse_count(c, t[3], "a component count")) : 1;
      if (a.components < 1 || a.components > 4) c.fail("SCALARS '" + t[1] + "' has " + t[3] + " components (1 to 4 allowed)");
      // LOOKUP_TABLE line (required by the format, tolerated when missing in ASCII files).
      TextCursor probe = c;
      const auto lt = keyword_line(probe);
      if (!lt.empty() && upper(lt[0]) == "LOOKUP_TABLE") c = probe;
      read_array(std::move(a), t[2]);
    } else if (kw == "VECTORS" || kw == "NORMALS") {
      if (t.size() < 3) c.fail(kw + " needs a name and a data type");
      read_array(LegacyArray{t[1], kw, 3}, t[2]);
    } else if (kw == "TENSORS") {
      if (t.size() < 3) c.fail("TENSORS needs a name and a data type");
      read_array(LegacyArray{t[1], kw, 9}, t[2]);
    } else if (kw == "TEXTURE_COORDINATES") {
      if (t.size() < 4) c.fail("TEXTURE_COORDINATES needs a name, a dimension and a data type");
      read_array(LegacyArray{t[1], kw, int(parse_count(c, t[2], "a dimension"))}, t[3]);
    } else if (kw == "FIELD") {
      if (t.size() < 3) c.fail("FIELD needs a name and an array count");
      const std::size_t n = parse_count(c, t[2], "an array count");
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t aline = c.line();
        const auto h = keyword_line(c);
        if (h.empty()) c.fail("unexpected end of file in FIELD '" + t[1] + "'");
        if (upper(h[0]) == "NULL_ARRAY") continue;
        if (upper(h[0]) == "METADATA") { skip_metadata(c); --i; continue; }
        if (h.size() < 4) c.fail("FIELD array line must be 'name components tuples type'");
        LegacyArray a{h[0], kw, int(parse_count(c, h[1], "a component count"))};
        const std::size_t nt = parse_count(c, h[2], "a tuple count");
        if (nt != tuples) {
          // Field data of another size (dataset-level FieldData): read and drop.
          if (nt > 0 && std::size_t(a.components) > kMaxSamples / nt) c.fail("FIELD array '" + h[0] + "' is absurdly large");
          read_values(c, binary, h[3], nt * std::size_t(a.components), tmp, h[0].c_str());
          continue;
        }
        a.line = aline;
        read_values(c, binary, h[3], nt * std::size_t(a.components), tmp, h[0].c_str());
        a.values.assign(tmp.begin(), tmp.end());
        out.push_back(std::move(a));
      }
    } else if (kw == "LOOKUP_TABLE") {
      if (t.size() < 3) c.fail("LOOKUP_TABLE needs a name and a size");
      const std::size_t n = parse_count(c, t[2], "a table size");
      if (binary) {
        if (n > c.remaining() / 4) c.fail("file is truncated: LOOKUP_TABLE declares " + t[2] + " entries");
        c.raw(n * 4, "lookup table");  // unsigned char RGBA
      }
      else read_values(c, false, "float", n * 4, tmp, "lookup table");
    } else {
      c.fail("unsupported section '" + t[0] + "'");
    }
  }
}

// Dataset-level FIELD data (e.g. TIME) before the geometry: read and dropped.
void skip_field_data(TextCursor& c, bool binary, const std::vector<std::string>& t) {
  if (t.size() < 3) c.fail("FIELD needs a name and an array count");
  std::vector<double> tmp;
  const std::size_t n = parse_count(c, t[2], "an array count");
  for (std::size_t i = 0; i < n; ++i) {
    const auto h = keyword_line(c);
    if (h.size() < 4) c.fail("FIELD array line must be 'name components tuples type'");
    const std::size_t comps = parse_count(c, h[1], "a component count"), nt = parse_count(c, h[2], "a tuple count");
    if (nt > 0 && comps > kMaxSamples / nt) c.fail("FIELD array '" + h[0] + "' is absurdly large");
    read_values(c, binary, h[3], comps * nt, tmp, h[0].c_str());
  }
}

// Keywords every dataset's geometry section shares: dataset-level FIELD data (skipped) and the
// start of the attribute blocks (sets `next`). False for anything else.
bool header_keyword(TextCursor& c, bool binary, const std::vector<std::string>& t, std::string& next) {
  const std::string kw = upper(t[0]);
  if (kw == "FIELD") {
    skip_field_data(c, binary, t);
    return true;
  }
  if (kw == "POINT_DATA" || kw == "CELL_DATA") {
    if (t.size() < 2) c.fail(kw + " needs a count");
    next = kw + " " + t[1];
    return true;
  }
  return false;
}

std::string describe(const std::vector<LegacyArray>& arrays) {
  std::string s;
  for (const auto& a : arrays) s += (s.empty() ? "" : ", ") + a.name + "(" + std::to_string(a.components) + ")";
  return s.empty() ? "none" : s;
}

glm::vec3 parse_vec3(TextCursor& c, const std::vector<std::string>& t, const char* what) {
  if (t.size() < 4) c.fail(std::string(what) + " needs three numbers");
  glm::vec3 v;
  for (int k = 0; k < 3; ++k) {
    const auto [end, ec] = std::from_chars(t[k + 1].data(), t[k + 1].data() + t[k + 1].size(), v[k]);
    if (ec != std::errc() || end != t[k + 1].data() + t[k + 1].size()) {
      c.fail(std::string(what) + ": '" + t[k + 1] + "' is not a number");
    }
    if (!std::isfinite(v[k])) c.fail(std::string(what) + ": '" + t[k + 1] + "' is not finite");
  }
  return v;
}

// A point index read as a number (VTK writes them as int or vtkIdType): integral, not negative,
// and small enough for 32 bits; else the line fails, naming `what`.
std::uint32_t point_index(TextCursor& c, double v, const std::string& what) {
  if (!(v >= 0.0 && v <= 4294967295.0) || v != std::floor(v)) {
    std::ostringstream s;
    s << what << ": " << v << " is not a point index (a whole number from 0)";
    c.fail(s.str());
  }
  return std::uint32_t(v);
}

}  // namespace

namespace {

// A STRUCTURED_POINTS file's grid (no samples) and every array of its point and cell data.
struct StructuredPoints {
  VectorField grid;
  std::vector<LegacyArray> points, cells;
};

StructuredPoints parse_structured_points(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  TextCursor c(text, path);
  const Header h = read_header(c);
  if (h.dataset != "STRUCTURED_POINTS") {
    c.fail("dataset is " + h.dataset + "; a vector field must be STRUCTURED_POINTS");
  }
  StructuredPoints out;
  VectorField& f = out.grid;
  bool have_dims = false, have_origin = false, have_spacing = false;
  std::size_t point_count = 0;
  std::string next;
  for (;;) {
    const auto t = keyword_line(c);
    if (t.empty()) c.fail("unexpected end of file before POINT_DATA");
    const std::string kw = upper(t[0]);
    if (kw == "DIMENSIONS") {
      if (t.size() < 4) c.fail("DIMENSIONS needs three integers");
      std::size_t d[3];
      for (int k = 0; k < 3; ++k) d[k] = parse_count(c, t[k + 1], "an integer dimension");
      const std::string dims = t[1] + " " + t[2] + " " + t[3];
      if (d[0] < 2 || d[1] < 2 || d[2] < 2) c.fail("DIMENSIONS " + dims + ": a vector field needs at least 2 samples along each axis");
      const std::optional<std::uint64_t> n = checked_product({d[0], d[1], d[2]});
      if (!n || *n > kMaxFieldSamples) {
        c.fail("DIMENSIONS " + dims + " is absurdly large (" + (n ? std::to_string(*n) : std::string("over 2^64")) +
               " samples; at most " + std::to_string(kMaxFieldSamples) + ")");
      }
      for (int k = 0; k < 3; ++k) f.dims[k] = int(d[k]);
      have_dims = true;
    } else if (kw == "ORIGIN") {
      f.origin = parse_vec3(c, t, "ORIGIN");
      have_origin = true;
    } else if (kw == "SPACING" || kw == "ASPECT_RATIO") {
      f.spacing = parse_vec3(c, t, kw.c_str());
      if (!(f.spacing.x > 0 && f.spacing.y > 0 && f.spacing.z > 0)) c.fail(kw + " must be positive");
      have_spacing = true;
    } else if (!header_keyword(c, h.binary, t, next)) {
      c.fail("unexpected '" + t[0] + "' in STRUCTURED_POINTS header");
    }
    if (!next.empty()) break;
  }
  if (!have_dims) c.fail("no DIMENSIONS before the data");
  if (!have_origin) f.origin = glm::vec3(0.f);
  if (!have_spacing) f.spacing = glm::vec3(1.f);
  std::vector<LegacyArray>& point_arrays = out.points;
  std::vector<LegacyArray>& cell_arrays = out.cells;
  const std::size_t cells = sample_count(f.dims - 1);
  bool have_cell_data = false;
  while (!next.empty()) {
    const auto t = split(next);
    const std::size_t n = parse_count(c, t[1], "a count");
    if (t[0] == "POINT_DATA") {
      point_count = n;
      if (n != sample_count(f.dims)) {
        c.fail("POINT_DATA " + t[1] + " does not match DIMENSIONS (" + std::to_string(sample_count(f.dims)) + " points)");
      }
      next = read_attribute_block(c, h.binary, n, point_arrays);
    } else {
      if (n != cells) c.fail("CELL_DATA " + t[1] + " does not match DIMENSIONS (" + std::to_string(cells) + " cells)");
      have_cell_data = true;
      next = read_attribute_block(c, h.binary, n, cell_arrays);
    }
  }
  if (point_count == 0 && !have_cell_data) c.fail("no POINT_DATA section");
  return out;
}

}  // namespace

VectorField read_vtk_structured_points(const std::filesystem::path& path, const FieldReadOptions& options, std::vector<std::string>* notes) {
  const StructuredPoints parsed = parse_structured_points(path);
  const std::vector<LegacyArray>& point_arrays = parsed.points;
  const std::vector<LegacyArray>& cell_arrays = parsed.cells;
  VectorField f = parsed.grid;
  const std::size_t cells = sample_count(f.dims - 1);
  // The named array, else the VECTORS, else the first with 3 components.
  auto choose = [&](const std::vector<LegacyArray>& arrays) -> const LegacyArray* {
    for (const auto& a : arrays)
      if (!options.array.empty() ? a.name == options.array : (a.kind == "VECTORS")) return &a;
    if (options.array.empty())
      for (const auto& a : arrays)
        if (a.components == 3) return &a;
    return nullptr;
  };
  const LegacyArray* pick = choose(point_arrays);
  const LegacyArray* cell_pick = pick ? nullptr : choose(cell_arrays);
  if (!pick && !cell_pick) {
    const std::string cell_list = cell_arrays.empty() ? "" : "; cell arrays: " + describe(cell_arrays);
    throw InputError(path, options.array.empty() ? "no 3-component point array (found: " + describe(point_arrays) + cell_list + ")"
                                                 : "no point array named '" + options.array + "' (found: " + describe(point_arrays) + cell_list + ")");
  }
  const LegacyArray& a = pick ? *pick : *cell_pick;
  if (a.components != 3) {
    throw InputError(path, a.line, "array '" + a.name + "' has " + std::to_string(a.components) + " components, a vector field needs 3");
  }
  if (pick) {
    f.samples.resize(sample_count(f.dims));
    std::memcpy(f.samples.data(), a.values.data(), f.samples.size() * sizeof(glm::vec3));
  } else {
    std::vector<glm::vec3> cell_values(cells);
    std::memcpy(cell_values.data(), a.values.data(), cells * sizeof(glm::vec3));
    for (glm::vec3& v : cell_values)  // an infinite cell is an error, as a point would be
      if (std::isinf(v.x) || std::isinf(v.y) || std::isinf(v.z)) throw InputError(path, a.line, "array '" + a.name + "' has an infinite value");
    f.samples = cell_to_point_average(f.dims, cell_values);
    if (notes) notes->push_back("cell array '" + a.name + "' converted to point data (each point the mean of the cells around it)");
  }
  check_samples(path, a.line, a.name, f, options);
  return f;
}

std::vector<float> read_vtk_point_scalar(const std::filesystem::path& path, const std::string& name) {
  const StructuredPoints parsed = parse_structured_points(path);
  for (const LegacyArray& a : parsed.points) {
    if (a.name != name) continue;
    if (a.components != 1) throw InputError(path, a.line, "array '" + name + "' has " + std::to_string(a.components) + " components; a scalar has 1");
    for (std::size_t i = 0; i < a.values.size(); ++i)
      if (std::isinf(a.values[i])) throw InputError(path, a.line, "array '" + name + "' has an infinite value at tuple " + std::to_string(i));
    return a.values;
  }
  const std::string cell_list = parsed.cells.empty() ? "" : "; cell arrays: " + describe(parsed.cells);
  throw InputError(path, "no point array named '" + name + "' (found: " + describe(parsed.points) + cell_list + ")");
}

LineSet read_vtk_polydata(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  TextCursor c(text, path);
  const Header h = read_header(c);
  if (h.dataset != "POLYDATA") c.fail("dataset is " + h.dataset + "; line sets must be POLYDATA");
  std::vector<glm::vec3> points;
  std::vector<std::vector<std::uint32_t>> lines;
  std::size_t other_cells = 0;
  std::vector<double> tmp;
  std::string next;
  for (;;) {
    const auto t = keyword_line(c);
    if (t.empty()) break;
    const std::string kw = upper(t[0]);
    if (kw == "POINTS") {
      if (t.size() < 3) c.fail("POINTS needs a count and a data type");
      const std::size_t n = parse_count(c, t[1], "a point count");
      if (n > kMaxSamples) c.fail("POINTS " + t[1] + " is absurd");
      read_values(c, h.binary, t[2], n * 3, tmp, "POINTS");
      points.resize(n);
      for (std::size_t i = 0; i < n; ++i) points[i] = glm::vec3(tmp[3 * i], tmp[3 * i + 1], tmp[3 * i + 2]);
    } else if (kw == "VERTICES" || kw == "LINES" || kw == "POLYGONS" || kw == "TRIANGLE_STRIPS") {
      if (t.size() < 3) c.fail(kw + " needs two counts");
      const std::size_t a = parse_count(c, t[1], "a cell count"), b = parse_count(c, t[2], "a size");
      std::vector<std::vector<std::uint32_t>> cells;
      if (h.major >= 5) {  // OFFSETS / CONNECTIVITY layout
        const auto o = keyword_line(c);
        if (o.size() < 2 || upper(o[0]) != "OFFSETS") c.fail("expected 'OFFSETS <type>' after " + kw);
        std::vector<double> offs, conn;
        read_values(c, h.binary, o[1], a, offs, "OFFSETS");
        const auto k = keyword_line(c);
        if (k.size() < 2 || upper(k[0]) != "CONNECTIVITY") c.fail("expected 'CONNECTIVITY <type>' after OFFSETS");
        read_values(c, h.binary, k[1], b, conn, "CONNECTIVITY");
        // Offsets start at 0, never decrease and end within the connectivity.
        std::vector<std::uint32_t> at(offs.size());
        for (std::size_t i = 0; i < offs.size(); ++i) {
          at[i] = point_index(c, offs[i], kw + " OFFSETS[" + std::to_string(i) + "]");
          if (at[i] > conn.size()) c.fail(kw + " OFFSETS[" + std::to_string(i) + "] = " + std::to_string(at[i]) + " lies beyond the " +
                                          std::to_string(conn.size()) + " CONNECTIVITY entries");
          if (i > 0 && at[i] < at[i - 1]) c.fail(kw + " OFFSETS[" + std::to_string(i) + "] = " + std::to_string(at[i]) + " is below the offset before it");
        }
        if (!at.empty() && at[0] != 0) c.fail(kw + " OFFSETS[0] must be 0, not " + std::to_string(at[0]));
        for (std::size_t i = 0; i + 1 < at.size(); ++i) {
          std::vector<std::uint32_t>& cell = cells.emplace_back();
          cell.reserve(at[i + 1] - at[i]);
          for (std::uint32_t j = at[i]; j < at[i + 1]; ++j) cell.push_back(point_index(c, conn[j], kw + " CONNECTIVITY[" + std::to_string(j) + "]"));
        }
      } else {
        read_values(c, h.binary, "int", b, tmp, kw.c_str());
        std::size_t at = 0;
        for (std::size_t i = 0; i < a; ++i) {
          if (at >= tmp.size()) c.fail(kw + ": cell " + std::to_string(i) + " lies beyond the declared size " + t[2]);
          const std::size_t k = point_index(c, tmp[at++], kw + ": the point count of cell " + std::to_string(i));
          if (k > tmp.size() - at) c.fail(kw + ": cell " + std::to_string(i) + " has " + std::to_string(k) + " points, more than the data left");
          std::vector<std::uint32_t>& cell = cells.emplace_back();
          cell.reserve(k);
          for (std::size_t j = 0; j < k; ++j) cell.push_back(point_index(c, tmp[at + j], kw + ": cell " + std::to_string(i) + " point " + std::to_string(j)));
          at += k;
        }
      }
      if (kw == "LINES") {
        for (auto& cell : cells) lines.push_back(std::move(cell));
      } else {
        other_cells += cells.size();
      }
    } else if (!header_keyword(c, h.binary, t, next)) {
      c.fail("unexpected '" + t[0] + "' in POLYDATA");
    }
    if (!next.empty()) break;
  }
  for (std::size_t l = 0; l < lines.size(); ++l) {
    for (std::uint32_t i : lines[l]) {
      if (i >= points.size()) {
        throw InputError(path, "LINES cell " + std::to_string(l) + " refers to point " + std::to_string(i) + ", there are only " + std::to_string(points.size()));
      }
    }
  }
  std::vector<LegacyArray> point_arrays, cell_arrays;
  while (!next.empty()) {
    const auto t = split(next);
    const std::size_t n = parse_count(c, t[1], "a count");
    if (t[0] == "POINT_DATA") {
      if (n != points.size()) c.fail("POINT_DATA " + t[1] + " does not match POINTS " + std::to_string(points.size()));
      next = read_attribute_block(c, h.binary, n, point_arrays);
    } else {
      if (n != lines.size() + other_cells) c.fail("CELL_DATA " + t[1] + " does not match the cell count " + std::to_string(lines.size() + other_cells));
      next = read_attribute_block(c, h.binary, n, cell_arrays);
    }
  }

  LineSet s;
  for (const auto& line : lines) {
    for (std::uint32_t i : line) s.positions.push_back(points[i]);
    s.offsets.push_back(std::uint32_t(s.positions.size()));
  }
  // One attribute per component: name_x, name_y, name_z, name_w, then name_4, ...
  auto component_name = [](const LegacyArray& a, int k) {
    static const char* suffix[] = {"_x", "_y", "_z", "_w"};
    if (a.components == 1) return a.name;
    std::string n = a.name;
    n += k < 4 ? std::string(suffix[k]) : "_" + std::to_string(k);
    return n;
  };
  for (const auto& a : point_arrays) {
    const bool is_normal = a.components == 3 && (a.kind == "NORMALS" || a.name == "normals" || a.name == "ribbon_normal");
    if (is_normal && s.normals.empty()) {
      for (const auto& line : lines)
        for (std::uint32_t i : line) s.normals.emplace_back(a.values[3 * i], a.values[3 * i + 1], a.values[3 * i + 2]);
      continue;
    }
    for (int k = 0; k < a.components; ++k) {
      std::vector<float> v;
      v.reserve(s.positions.size());
      for (const auto& line : lines)
        for (std::uint32_t i : line) v.push_back(a.values[std::size_t(a.components) * i + k]);
      s.set_vertex_attribute(component_name(a, k), std::move(v));
    }
  }
  // Cell data maps to lines only when the file holds nothing but lines (cells are ordered
  // vertices, lines, polygons, strips; anything else would need a shift we cannot know here).
  if (other_cells == 0) {
    for (const auto& a : cell_arrays) {
      for (int k = 0; k < a.components; ++k) {
        std::vector<float> v(lines.size());
        for (std::size_t l = 0; l < lines.size(); ++l) v[l] = a.values[std::size_t(a.components) * l + k];
        s.set_line_attribute(component_name(a, k), std::move(v));
      }
    }
  }
  try {
    validate(s);
  } catch (const std::invalid_argument& e) {
    throw InputError(path, e.what());
  }
  return s;
}

namespace {

std::string vtk_name(const std::string& n) {
  std::string s = n.empty() ? "unnamed" : n;
  for (char& ch : s)
    if (ch == ' ' || ch == '\t' || ch == '\n') ch = '_';
  return s;
}

void put_be_floats(std::ostream& o, const float* v, std::size_t n) {
  std::vector<std::uint32_t> buf(n);
  std::memcpy(buf.data(), v, n * 4);
  for (auto& u : buf) u = byte_swap(u);
  o.write(reinterpret_cast<const char*>(buf.data()), std::streamsize(n * 4));
  o << '\n';
}

void put_floats(std::ostream& o, const float* v, std::size_t n, VtkEncoding e, std::size_t per_line) {
  if (e == VtkEncoding::Binary) return put_be_floats(o, v, n);
  char buf[32];
  for (std::size_t i = 0; i < n; ++i) {
    const auto r = std::to_chars(buf, buf + sizeof buf, v[i]);
    o.write(buf, r.ptr - buf);
    o << ((i + 1) % per_line == 0 || i + 1 == n ? '\n' : ' ');
  }
}

void put_ints(std::ostream& o, const std::vector<std::int32_t>& v, VtkEncoding e) {
  if (e == VtkEncoding::Binary) {
    std::vector<std::uint32_t> buf(v.size());
    std::memcpy(buf.data(), v.data(), v.size() * 4);
    for (auto& u : buf) u = byte_swap(u);
    o.write(reinterpret_cast<const char*>(buf.data()), std::streamsize(buf.size() * 4));
    o << '\n';
    return;
  }
  for (std::size_t i = 0; i < v.size(); ++i) o << v[i] << (i + 1 == v.size() ? '\n' : ' ');
}

void put_header(std::ostream& o, const char* title, VtkEncoding e, const char* dataset) {
  o << "# vtk DataFile Version 3.0\n" << title << "\n" << (e == VtkEncoding::Binary ? "BINARY" : "ASCII")
    << "\nDATASET " << dataset << "\n";
}

}  // namespace

void write_vtk_structured_points(const std::filesystem::path& path, const VectorField& f, VtkEncoding e,
                                 const std::string& array_name) {
  validate(f);
  write_file_atomic(path, [&](std::ostream& o) {
    put_header(o, "flowcave vector field", e, "STRUCTURED_POINTS");
    char buf[96];
    auto vec = [&](glm::vec3 v) {
      std::string s;
      for (int k = 0; k < 3; ++k) {
        const auto r = std::to_chars(buf, buf + 32, v[k]);
        s += std::string(buf, r.ptr) + (k < 2 ? " " : "");
      }
      return s;
    };
    o << "DIMENSIONS " << f.dims.x << " " << f.dims.y << " " << f.dims.z << "\n";
    o << "ORIGIN " << vec(f.origin) << "\nSPACING " << vec(f.spacing) << "\n";
    o << "POINT_DATA " << f.samples.size() << "\nVECTORS " << vtk_name(array_name) << " float\n";
    put_floats(o, &f.samples[0].x, f.samples.size() * 3, e, 3);
  });
}

void write_vtk_polydata(const std::filesystem::path& path, const LineSet& s, VtkEncoding e,
                        const std::function<void(std::int64_t, std::int64_t)>& progress) {
  validate(s);
  const std::int64_t arrays = 2 + std::int64_t(s.vertex_attributes.size() + s.line_attributes.size()) + !s.normals.empty();
  std::int64_t written = 0;
  auto wrote = [&] {
    if (progress) progress(++written, arrays);
  };
  write_file_atomic(path, [&](std::ostream& o) {
    put_header(o, "flowcave lines", e, "POLYDATA");
    o << "POINTS " << s.vertex_count() << " float\n";
    if (s.vertex_count()) put_floats(o, &s.positions[0].x, s.vertex_count() * 3, e, 3);
    wrote();
    std::vector<std::int32_t> cells;
    cells.reserve(s.line_count() + s.vertex_count());
    for (std::size_t l = 0; l < s.line_count(); ++l) {
      cells.push_back(std::int32_t(s.line_size(l)));
      for (std::uint32_t i = s.offsets[l]; i < s.offsets[l + 1]; ++i) cells.push_back(std::int32_t(i));
    }
    o << "LINES " << s.line_count() << " " << cells.size() << "\n";
    if (!cells.empty()) put_ints(o, cells, e);
    wrote();
    if (s.vertex_count() && (!s.vertex_attributes.empty() || !s.normals.empty())) {
      o << "POINT_DATA " << s.vertex_count() << "\n";
      for (const Attribute& a : s.vertex_attributes) {
        o << "SCALARS " << vtk_name(a.name) << " float 1\nLOOKUP_TABLE default\n";
        put_floats(o, a.values.data(), a.values.size(), e, 9);
        wrote();
      }
      if (!s.normals.empty()) {
        o << "NORMALS ribbon_normal float\n";
        put_floats(o, &s.normals[0].x, s.normals.size() * 3, e, 3);
        wrote();
      }
    }
    if (s.line_count() && !s.line_attributes.empty()) {
      o << "CELL_DATA " << s.line_count() << "\n";
      for (const Attribute& a : s.line_attributes) {
        o << "SCALARS " << vtk_name(a.name) << " float 1\nLOOKUP_TABLE default\n";
        put_floats(o, a.values.data(), a.values.size(), e, 9);
        wrote();
      }
    }
  });
}

void write_vtk_mesh(const std::filesystem::path& path, const Mesh& m, VtkEncoding e) {
  write_file_atomic(path, [&](std::ostream& o) {
    put_header(o, "flowcave mesh", e, "POLYDATA");
    o << "POINTS " << m.vertex_count() << " float\n";
    if (m.vertex_count()) put_floats(o, &m.positions[0].x, m.vertex_count() * 3, e, 3);
    std::vector<std::int32_t> cells;
    cells.reserve(m.triangle_count() * 4);
    for (std::size_t t = 0; t < m.triangle_count(); ++t) {
      cells.push_back(3);
      for (int k = 0; k < 3; ++k) cells.push_back(std::int32_t(m.indices[3 * t + std::size_t(k)]));
    }
    o << "POLYGONS " << m.triangle_count() << " " << cells.size() << "\n";
    if (!cells.empty()) put_ints(o, cells, e);
    if (!m.vertex_count()) return;
    o << "POINT_DATA " << m.vertex_count() << "\nNORMALS normals float\n";
    put_floats(o, &m.normals[0].x, m.vertex_count() * 3, e, 3);
    auto per_point = [&](const char* name, auto ring_value) {
      std::vector<float> v(m.vertex_count());
      for (std::size_t i = 0; i < v.size(); ++i) v[i] = float(ring_value(m.ring_of_vertex[i]));
      o << "SCALARS " << name << " float 1\nLOOKUP_TABLE default\n";
      put_floats(o, v.data(), v.size(), e, 9);
    };
    per_point("t", [&](std::uint32_t r) { return m.ring_t[r]; });
    per_point("value", [&](std::uint32_t r) { return m.ring_value[r]; });
    if (!m.ring_color.empty()) per_point("color_value", [&](std::uint32_t r) { return m.ring_color[r]; });
    per_point("radius", [&](std::uint32_t r) { return m.ring_radius[r]; });
    per_point("opacity", [&](std::uint32_t r) { return m.ring_opacity[r]; });
    per_point("ao", [&](std::uint32_t r) { return m.ring_ao[r]; });
    per_point("line", [&](std::uint32_t r) { return m.ring_line[r]; });
  });
}

}  // namespace fc

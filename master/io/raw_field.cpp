#include "master/io/raw_field.h"

#include <bit>

#include "core/bytes.h"
#include <cmath>
#include <cstring>

#include <nlohmann/json.hpp>

#include "master/io/field_samples.h"
#include "master/io/file_bytes.h"
#include "master/io/input_error.h"

namespace fc {

VectorField read_raw_field(const std::filesystem::path& path, const FieldReadOptions& options) {
  const std::string text = read_file(path);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is the offset where parsing failed: turn it into a line.
    const std::size_t line = std::size_t(std::count(text.begin(), text.begin() + std::min(e.byte, text.size()), '\n')) + 1;
    throw InputError(path, line, std::string("invalid JSON: ") + e.what());
  } catch (const nlohmann::json::exception& e) {  // e.g. a number out of range: 1e999
    throw InputError(path, std::string("invalid JSON: ") + e.what());
  }
  auto fail = [&](const std::string& pointer, const std::string& msg) -> InputError {
    return InputError(path, pointer + ": " + msg);
  };
  if (!j.is_object()) throw fail("/", "the header must be a JSON object");
  for (const auto& [key, value] : j.items()) {
    (void)value;
    if (key != "dims" && key != "origin" && key != "spacing" && key != "data" && key != "byte_order" && key != "components" && key != "format") {
      throw fail("/" + key, "unknown key (known: dims, origin, spacing, data, byte_order, components, format)");
    }
  }
  auto vec3 = [&](const char* key, bool required, glm::vec3 fallback) {
    if (!j.contains(key)) {
      if (required) throw fail(std::string("/") + key, "missing");
      return fallback;
    }
    const auto& a = j[key];
    if (!a.is_array() || a.size() != 3) throw fail(std::string("/") + key, "must be an array of 3 numbers");
    glm::vec3 v;
    for (int k = 0; k < 3; ++k) {
      if (!a[k].is_number()) throw fail(std::string("/") + key + "/" + std::to_string(k), "must be a number");
      v[k] = a[k].get<float>();
      if (!std::isfinite(v[k])) throw fail(std::string("/") + key + "/" + std::to_string(k), "must be finite");
    }
    return v;
  };
  VectorField f;
  if (!j.contains("dims")) throw fail("/dims", "missing");
  const auto& d = j["dims"];
  if (!d.is_array() || d.size() != 3) throw fail("/dims", "must be an array of 3 integers");
  for (int k = 0; k < 3; ++k) {
    if (!d[k].is_number_integer()) throw fail("/dims/" + std::to_string(k), "must be an integer");
    const std::int64_t v = d[k].get<std::int64_t>();
    if (v < 2) throw fail("/dims/" + std::to_string(k), std::to_string(v) + ": a vector field needs at least 2 samples along each axis");
    if (v > (1 << 20)) throw fail("/dims/" + std::to_string(k), std::to_string(v) + " is absurd");
    f.dims[k] = int(v);
  }
  if (sample_count(f.dims) == 0) throw fail("/dims", "grid is absurdly large (more than " + std::to_string(kMaxFieldSamples) + " samples)");
  f.origin = vec3("origin", false, glm::vec3(0.f));
  f.spacing = vec3("spacing", false, glm::vec3(1.f));
  for (int k = 0; k < 3; ++k)
    if (!(f.spacing[k] > 0)) throw fail("/spacing/" + std::to_string(k), "must be positive");
  if (j.contains("components") && j["components"] != 3) throw fail("/components", "must be 3 (a vector field)");
  if (j.contains("format") && j["format"] != "float32") throw fail("/format", "only \"float32\" is supported");
  bool big = false;
  if (j.contains("byte_order")) {
    if (j["byte_order"] == "big") big = true;
    else if (j["byte_order"] != "little") throw fail("/byte_order", "must be \"little\" or \"big\"");
  }
  if (!j.contains("data") || !j["data"].is_string()) throw fail("/data", "missing, or not a file name");
  const std::filesystem::path data = path.parent_path() / j["data"].get<std::string>();
  const std::string bytes = read_file(data);
  const std::size_t expect = sample_count(f.dims) * 12;
  if (bytes.size() != expect) {
    throw InputError(data, std::to_string(bytes.size()) + " bytes, but dims " + std::to_string(f.dims.x) + "x" +
                               std::to_string(f.dims.y) + "x" + std::to_string(f.dims.z) + " of float32 x 3 need " + std::to_string(expect) +
                               (bytes.size() < expect ? " (truncated?)" : ""));
  }
  f.samples.resize(sample_count(f.dims));
  std::memcpy(f.samples.data(), bytes.data(), expect);
  if (big) {
    auto* u = reinterpret_cast<std::uint32_t*>(f.samples.data());
    for (std::size_t i = 0; i < f.samples.size() * 3; ++i) u[i] = byte_swap(u[i]);
  }
  check_samples(data, 0, "float32 x 3", f, options);
  return f;
}

void write_raw_field(const std::filesystem::path& header, const VectorField& f) {
  validate(f);
  std::filesystem::path data = header;
  data.replace_extension(".raw");
  write_file_atomic(data, [&](std::ostream& o) {
    o.write(reinterpret_cast<const char*>(f.samples.data()), std::streamsize(f.samples.size() * sizeof(glm::vec3)));
  });
  const nlohmann::json j = {{"dims", {f.dims.x, f.dims.y, f.dims.z}},
                            {"origin", {f.origin.x, f.origin.y, f.origin.z}},
                            {"spacing", {f.spacing.x, f.spacing.y, f.spacing.z}},
                            {"data", data.filename().string()},
                            {"format", "float32"},
                            {"byte_order", "little"},
                            {"components", 3}};
  write_file_atomic(header, [&](std::ostream& o) { o << j.dump(2) << "\n"; });
}

}  // namespace fc

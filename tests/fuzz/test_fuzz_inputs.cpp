// A bounded fuzz pass over every reader and config parser: a few hundred mutants of each test
// input (bytes flipped, truncated, numbers replaced by huge counts, NaN and Inf, JSON values of
// the wrong type), each of which must either read or end in that reader's own error, named.
// Anything else fails: another exception (std::bad_alloc, a JSON library error without the
// file's name) here, and a crash or undefined behaviour under the sanitizer build, where CI
// runs this too (scripts/test.sh). FLOWCAVE_FUZZ_MUTANTS sets the count (default 300).
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "config/config_error.h"
#include "config/display.h"
#include "core/bytes.h"
#include "core/serialize.h"
#include "gpu/seed/seeding.h"
#include "master/input/dtrack.h"
#include "master/input/hid_reports.h"
#include "master/input/input_recording.h"
#include "master/input/input_session.h"
#include "master/io/field_file.h"
#include "master/io/input_error.h"
#include "master/io/seed_file.h"
#include "master/scene_file.h"
#include "master/session/edit_script.h"
#include "tests/renderer/render_fixtures.h"
#include "tests/test_paths.h"

namespace fc {
namespace {

int mutant_count() {
  if (const char* n = std::getenv("FLOWCAVE_FUZZ_MUTANTS"); n && *n) return std::max(1, std::atoi(n));
  return 300;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Numbers a hostile or broken writer puts where counts, sizes and coordinates go.
const char* const kHostileNumbers[] = {"0",          "-1",         "2147483647", "2147483648", "4294967296", "18446744073709551616",
                                       "1e999",      "-1e999",     "nan",        "inf",        "-inf",       "1e-45",
                                       "0.5",        "2.7",        "99999999999999999999",     "-2147483649"};

class Mutator {
 public:
  explicit Mutator(std::uint64_t seed) : rng_{seed} {}

  std::size_t below(std::size_t n) { return n ? std::size_t(rng_.next() % n) : 0; }

  // One of the byte-level mutations.
  std::string bytes(std::string s) {
    if (s.empty()) return s;
    switch (below(6)) {
      case 0:  // flip a few bytes
        for (std::size_t k = 0, n = 1 + below(4); k < n; ++k) s[below(s.size())] = char(rng_.next());
        return s;
      case 1:  // truncate
        s.resize(below(s.size()));
        return s;
      case 2:  // a number replaced by a hostile one
      case 3: {
        const std::size_t at = s.find_first_of("0123456789", below(s.size()));
        if (at == std::string::npos) return bytes(std::move(s));
        std::size_t end = at;
        while (end < s.size() && (std::isdigit(static_cast<unsigned char>(s[end])) || s[end] == '.' || s[end] == 'e' || s[end] == '-')) ++end;
        return s.substr(0, at) + kHostileNumbers[below(std::size(kHostileNumbers))] + s.substr(end);
      }
      case 4: {  // a line dropped or doubled
        const std::size_t a = s.rfind('\n', below(s.size()));
        const std::size_t b = s.find('\n', a == std::string::npos ? 0 : a + 1);
        if (a == std::string::npos || b == std::string::npos) return bytes(std::move(s));
        const std::string line = s.substr(a + 1, b - a);
        return below(2) ? s.erase(a + 1, b - a) : s.insert(a + 1, line);
      }
      default: {  // an aligned word of a binary section set to a size no one has
        const std::size_t at = below(s.size() / 4) * 4;
        const std::uint32_t words[] = {0xffffffffu, 0x7fffffffu, 0u, 0x80000000u, 0x7f800000u /* +inf */, 0x7fc00000u /* nan */};
        const std::uint32_t w = words[below(std::size(words))];
        for (int k = 0; k < 4 && at + std::size_t(k) < s.size(); ++k) s[at + std::size_t(k)] = char(w >> (8 * k));
        return s;
      }
    }
  }

  // A JSON document with one value changed to another type, a key dropped or an unknown one
  // added; half of the time a byte-level mutation instead.
  std::string json(const std::string& text) {
    nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_discarded() || below(2)) return bytes(text);
    nlohmann::json* node = &j;
    for (int depth = 0; depth < 6 && (node->is_object() || node->is_array()) && !node->empty() && below(4); ++depth) {
      auto it = node->begin();
      std::advance(it, std::ptrdiff_t(below(node->size())));
      node = &*it;
    }
    const nlohmann::json wrong[] = {nullptr, true, "text", 1e308, -5, nlohmann::json::array(), nlohmann::json::object(),
                                    {1, 2, 3}, 4294967296.0, 2147483648ll, "nan"};
    if (node->is_object() && !node->empty() && below(3) == 0) {
      auto it = node->begin();
      std::advance(it, std::ptrdiff_t(below(node->size())));
      node->erase(it.key());
    } else if (node->is_object() && below(4) == 0) {
      (*node)["unexpected_key"] = 1;
    } else {
      *node = wrong[below(std::size(wrong))];
    }
    return j.dump(below(2) ? 2 : -1);
  }

 private:
  SplitMix64 rng_;
};

// Runs `read` on `count` mutants of each seed input (written to `name` in the test's scratch
// folder); `expected` says whether an exception is the reader's own error. Unexpected ones are
// reported with the mutant kept beside it.
void fuzz(const std::string& name, const std::vector<std::string>& seeds, bool json, const std::function<void(const std::filesystem::path&)>& read,
          const std::function<bool(const std::exception&)>& expected) {
  ASSERT_FALSE(seeds.empty());
  const auto dir = test::scratch_dir();
  const auto path = dir / name;
  Mutator m(0x5eed0000 + std::hash<std::string>{}(name));
  const int count = mutant_count();
  int failures = 0, rejected = 0;
  for (int i = 0; i < count && failures < 5; ++i) {
    const std::string& seed = seeds[std::size_t(i) % seeds.size()];
    const std::string mutant = json ? m.json(seed) : m.bytes(seed);
    std::ofstream(path, std::ios::binary | std::ios::trunc) << mutant;
    try {
      read(path);
    } catch (const std::exception& e) {
      if (expected(e)) {
        ++rejected;
        continue;
      }
      const auto kept = dir / ("unexpected_" + std::to_string(i) + "_" + name);
      std::ofstream(kept, std::ios::binary) << mutant;
      ADD_FAILURE() << name << " mutant " << i << " threw something other than its reader's error: " << e.what() << " (kept as " << kept << ")";
      ++failures;
    }
  }
  EXPECT_GT(rejected, 0) << "no mutant was rejected: the mutations do not reach the reader";
}

template <class E>
bool is(const std::exception& e) {
  return dynamic_cast<const E*>(&e) != nullptr;
}

// Errors name the file they are about.
std::function<bool(const std::exception&)> input_error_naming(const std::string& file) {
  return [file](const std::exception& e) {
    if (!is<InputError>(e)) return false;
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << "the error does not name " << file << ": " << e.what();
    return true;
  };
}

std::vector<std::string> files(const std::vector<std::filesystem::path>& paths) {
  std::vector<std::string> out;
  for (const auto& p : paths) out.push_back(slurp(p));
  return out;
}

std::vector<std::filesystem::path> folder(const std::filesystem::path& dir, const std::string& extension) {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == extension) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

const std::filesystem::path kSource = std::filesystem::path(FC_TEST_DATA_DIR).parent_path().parent_path();

TEST(Fuzz, LegacyFields) {
  for (const char* f : {"field_legacy_ascii.vtk", "field_legacy_binary.vtk"})
    fuzz(f, {slurp(test::data_file(f))}, false, [](const auto& p) { read_field_file(p); }, input_error_naming(f));
}

TEST(Fuzz, VtiFields) {
  for (const char* f : {"field_ascii.vti", "field_binary.vti", "field_binary_zlib.vti", "field_appended_raw.vti", "field_appended_zlib64.vti"})
    fuzz(f, {slurp(test::data_file(f))}, false, [](const auto& p) { read_field_file(p); }, input_error_naming(f));
}

TEST(Fuzz, RawFieldHeaders) {
  const auto dir = test::scratch_dir();
  std::string raw(2 * 3 * 4 * 12, '\0');
  std::ofstream(dir / "f.raw", std::ios::binary) << raw;
  const std::string header = R"({"dims": [2, 3, 4], "origin": [0, 0, 0], "spacing": [0.5, 0.5, 0.5], "data": "f.raw", "format": "float32", "byte_order": "little", "components": 3})";
  // The data file's own errors name it; the header's name the header.
  fuzz("f.json", {header}, true, [](const auto& p) { read_field_file(p); }, [](const std::exception& e) { return is<InputError>(e); });
}

TEST(Fuzz, LineFiles) {
  for (const char* f : {"lines_ascii.vtk", "lines_binary.vtk"})
    fuzz(f, {slurp(test::data_file(f))}, false, [](const auto& p) { read_line_file(p); }, input_error_naming(f));
  const std::string v5 = "# vtk DataFile Version 5.1\nlines\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n0 0 0 1 0 0 1 1 0 2 1 0\n"
                         "LINES 3 5\nOFFSETS vtktypeint64\n0 3 5\nCONNECTIVITY vtktypeint64\n0 1 2 2 3\nCELL_DATA 2\nSCALARS id float 1\nLOOKUP_TABLE default\n0 1\n";
  fuzz("lines_v5.vtk", {v5}, false, [](const auto& p) { read_line_file(p); }, input_error_naming("lines_v5.vtk"));
  fuzz("lines.obj", {"# two lines\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 2 1 1\nl 1 2 3\nl 3 4\n"}, false, [](const auto& p) { read_line_file(p); },
       input_error_naming("lines.obj"));
}

TEST(Fuzz, SeedFiles) {
  fuzz("seeds.txt", {"# seeds\n0 0 0\n0.5, 0.25, 1\n1e-3 2 3\n"}, false, [](const auto& p) { read_seed_file(p); }, input_error_naming("seeds.txt"));
}

TEST(Fuzz, DisplayFiles) {
  std::vector<std::filesystem::path> displays = folder(kSource / "config" / "displays", ".json");
  displays.push_back(test::data_file("wall3x1.json"));
  displays.push_back(test::data_file("wall4x3_turned.json"));
  fuzz("display.json", files(displays), true, [](const auto& p) { load_display(p.string()); }, [](const std::exception& e) {
    if (!is<ConfigError>(e)) return false;
    EXPECT_NE(std::string(e.what()).find("display.json"), std::string::npos) << e.what();
    return true;
  });
}

TEST(Fuzz, SceneFiles) {
  fuzz("scene.json", files(folder(kSource / "config" / "scenes", ".json")), true, [](const auto& p) { read_scene_file(p); },
       input_error_naming("scene.json"));
}

// Edits files, and their patches applied to a scene as a session applies them: a garbled
// line is an error naming the file and line, a garbled patch a refusal naming its JSON path.
TEST(Fuzz, EditScriptsAndTheirPatches) {
  const std::string script = "# a session's edits\n"
                             "{\"frame\": 2, \"patch\": {\"render\": {\"colormap\": \"magma\", \"alpha\": 0.5, \"lines\": {\"halo\": \"opaque\"}}}}\n"
                             "{\"frame\": 4, \"patch\": {\"filters\": [\"length>=0.4\"], \"seeding\": {\"count\": 20, \"rake\": [0, 0, 0, 1, 1, 1]}}}\n"
                             "{\"frame\": 9, \"patch\": {\"extrusion\": {\"radius\": 0.02, \"radius_kernel\": {\"shape\": \"ramps\", \"ramps\": 3}}}}\n";
  fuzz("edits.jsonl", {script}, false,
       [](const std::filesystem::path& p) {
         SceneSpec spec;
         for (const ScriptedEdit& e : read_edit_script(p)) spec = patched_spec(spec, e.patch);
       },
       [](const std::exception& e) {
         if (is<ConfigError>(e)) return true;
         if (!is<InputError>(e)) return false;
         EXPECT_NE(std::string(e.what()).find("edits.jsonl:"), std::string::npos) << "the error does not name the file and line: " << e.what();
         return true;
       });
}

TEST(Fuzz, InputRecordingsAndTheirPlayback) {
  const InputConfig config = load_display((kSource / "config" / "displays" / "cave4_tracked.json").string()).input;
  fuzz("session.jsonl", {slurp(test::data_file("cave_session.jsonl"))}, false,
       [&](const auto& p) {
         // Read, then played back through the same parsers as live devices: garbled events
         // are dropped and counted, never fatal.
         InputRecording r = read_input_recording(p.string());
         const std::uint64_t frames = std::min<std::uint64_t>(r.last_frame() + 1, 64);
         InputSession session(config, std::move(r), [](const std::string&) {});
         for (std::uint64_t f = 0; f < frames; ++f) session.poll(f, double(f) / 60.0);
       },
       input_error_naming("session.jsonl"));
}

TEST(Fuzz, DTrackPackets) {
  std::vector<std::string> packets;
  for (const InputEvent& e : read_input_recording(test::data_file("cave_session.jsonl").string()).events)
    if (e.source == InputSource::DTrack) packets.push_back(e.data);
  ASSERT_FALSE(packets.empty());
  fuzz("packet.txt", packets, false, [](const auto& p) { parse_dtrack_packet(slurp(p)); }, [](const std::exception& e) { return is<DTrackError>(e); });
}

TEST(Fuzz, HidReports) {
  GamepadConfig pad;
  pad.report_size = 8;
  pad.axes = {{1, 8, false, 0.f, 255.f, 0}, {2, 16, true, -32768.f, 32767.f, 3}};
  pad.buttons = {{5, 4, InputAction::Grab}, {7, 7, InputAction::Pick}};
  const std::vector<std::string> reports = {std::string("\x01\x10\x00\xf0\xff\x00\x00\x00\x00\x00\x00\x00\x00", 13), std::string("\x02\x00\x01\x00\x02\x00\x03", 7),
                                            std::string("\x03\x03\x00", 3), std::string("\x00\x80\x00\x80\x00\x10\x00\x00", 8)};
  fuzz("report.bin", reports, false,
       [&](const auto& p) {
         const std::string r = slurp(p);
         const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(r.data()), r.size());
         SpaceMouseCounts counts;
         apply_spacemouse_report(bytes, counts);
         spacemouse_axes(counts, SpaceMouseConfig{});
         parse_gamepad_report(bytes, pad);
       },
       [](const std::exception& e) { return is<HidReportError>(e); });
}

// A byte image with its header's size and checksum made right again, so mutations reach the
// parser behind them.
std::string resealed(std::string image) {
  if (image.size() < 24) return image;
  const std::uint64_t size = image.size() - 24;
  const std::uint64_t sum = checksum64(std::as_bytes(std::span(image.data() + 24, std::size_t(size))));
  std::memcpy(image.data() + 8, &size, 8);
  std::memcpy(image.data() + 16, &sum, 8);
  return image;
}

TEST(Fuzz, SceneImages) {
  Scene scene = single_surface_scene(test::straight_tube(0.5f, make_circle(6), 0.1f));
  LineSurface lines;
  lines.lines.positions = {{0, 0, 0}, {1, 1, 1}};
  lines.lines.offsets = {0, 2};
  lines.lines.color_value = lines.lines.opacity_value = {0.f, 1.f};
  lines.lines.arc_length = {0.f, 1.7f};
  scene.lines.push_back(lines);
  auto image = [](const std::vector<std::byte>& b) { return std::string(reinterpret_cast<const char*>(b.data()), b.size()); };
  auto bytes_of = [](const std::string& s) { return std::as_bytes(std::span(s.data(), s.size())); };
  fuzz("scene.fcscene", {image(serialize(scene))}, false, [&](const auto& p) { deserialize_scene(bytes_of(resealed(slurp(p)))); },
       [](const std::exception& e) { return is<SerializationError>(e); });
  LineSet s;
  const glm::vec3 pts[] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  append_line(s, pts, 3);
  s.set_vertex_attribute("t", {0.f, 0.5f, 1.f});
  s.set_line_attribute("length", {2.f});
  fuzz("lines.fclines", {image(serialize(s))}, false, [&](const auto& p) { deserialize_line_set(bytes_of(resealed(slurp(p)))); },
       [](const std::exception& e) { return is<SerializationError>(e); });
}

}  // namespace
}  // namespace fc

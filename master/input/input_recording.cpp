#include "master/input/input_recording.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include "config/config_error.h"
#include "master/io/input_error.h"

namespace fc {

namespace {
bool binary(InputSource s) { return s == InputSource::SpaceMouse || s == InputSource::Gamepad; }

std::string to_hex(const std::string& bytes) {
  static const char digits[] = "0123456789abcdef";
  std::string h;
  for (unsigned char c : bytes) h += digits[c >> 4], h += digits[c & 15];
  return h;
}

std::string from_hex(const std::string& hex, const std::string& where) {
  if (hex.size() % 2) throw std::invalid_argument(where + ": hex data of odd length");
  auto digit = [&](char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    throw std::invalid_argument(where + ": '" + std::string(1, c) + "' is not a hex digit");
  };
  std::string bytes;
  for (std::size_t i = 0; i < hex.size(); i += 2) bytes += char(digit(hex[i]) << 4 | digit(hex[i + 1]));
  return bytes;
}
constexpr InputSource kSources[] = {InputSource::SpaceMouse, InputSource::Gamepad, InputSource::DTrack, InputSource::Keys,
                                    InputSource::Wand,       InputSource::Head,    InputSource::Edit,   InputSource::Rebuilt,
                                    InputSource::View,       InputSource::Console, InputSource::End};

nlohmann::json numbers(const float* v, int n) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < n; ++i) a.push_back(v[i]);
  return a;
}

void read_numbers(const nlohmann::json& j, const std::string& path, float* v, int n) {
  if (!j.is_array() || int(j.size()) != n) throw std::invalid_argument(path + ": must be " + std::to_string(n) + " numbers");
  for (int i = 0; i < n; ++i) {
    if (!j[i].is_number() || !std::isfinite(j[i].get<double>())) throw std::invalid_argument(path + "/" + std::to_string(i) + ": must be a finite number");
    v[i] = j[i].get<float>();
  }
}

nlohmann::json start_json(const RecordingStart& s) {
  const NavigationState& n = s.navigation;
  return {{"frame", s.frame},
          {"time", s.time},
          {"previous_time", s.previous_time},
          {"scene", s.scene},
          {"navigation",
           {{"home", numbers(glm::value_ptr(n.home), 16)},
            {"navigation", numbers(glm::value_ptr(n.navigation), 16)},
            {"centre", numbers(glm::value_ptr(n.centre), 3)},
            {"radius", n.radius},
            {"speed", n.speed},
            {"mode", navigation_mode_name(n.mode)}}}};
}

// The first line's "start" (where: "line 1"); throws std::invalid_argument with the JSON path.
RecordingStart parse_start(const nlohmann::json& j) {
  if (!j.is_object()) throw std::invalid_argument("/start: must be an object");
  RecordingStart s;
  if (!j.contains("frame") || !j["frame"].is_number_unsigned()) throw std::invalid_argument("/start/frame: missing or not a frame number");
  if (!j.contains("time") || !j["time"].is_number() || !std::isfinite(j["time"].get<double>())) throw std::invalid_argument("/start/time: missing or not a number");
  if (!j.contains("previous_time") || !j["previous_time"].is_number() || !(j["previous_time"].get<double>() <= j["time"].get<double>()))
    throw std::invalid_argument("/start/previous_time: missing or not a number up to /start/time");
  if (!j.contains("scene") || !j["scene"].is_object()) throw std::invalid_argument("/start/scene: missing or not a scene spec");
  if (!j.contains("navigation") || !j["navigation"].is_object()) throw std::invalid_argument("/start/navigation: missing or not an object");
  s.frame = j["frame"].get<std::uint64_t>();
  s.time = j["time"].get<double>();
  s.previous_time = j["previous_time"].get<double>();
  s.scene = j["scene"];
  const nlohmann::json& n = j["navigation"];
  for (const char* key : {"home", "navigation", "centre", "radius", "speed", "mode"})
    if (!n.contains(key)) throw std::invalid_argument(std::string("/start/navigation/") + key + ": missing");
  read_numbers(n["home"], "/start/navigation/home", glm::value_ptr(s.navigation.home), 16);
  read_numbers(n["navigation"], "/start/navigation/navigation", glm::value_ptr(s.navigation.navigation), 16);
  read_numbers(n["centre"], "/start/navigation/centre", glm::value_ptr(s.navigation.centre), 3);
  read_numbers(nlohmann::json::array({n["radius"]}), "/start/navigation/radius", &s.navigation.radius, 1);
  read_numbers(nlohmann::json::array({n["speed"]}), "/start/navigation/speed", &s.navigation.speed, 1);
  if (!(s.navigation.radius > 0.f)) throw std::invalid_argument("/start/navigation/radius: must be positive");
  if (!(s.navigation.speed > 0.f)) throw std::invalid_argument("/start/navigation/speed: must be positive");
  if (!n["mode"].is_string()) throw std::invalid_argument("/start/navigation/mode: must be orbit, fly or walk");
  try {
    s.navigation.mode = parse_navigation_mode(n["mode"].get<std::string>(), "/start/navigation/mode");
  } catch (const ConfigError& e) {
    throw std::invalid_argument(e.path + ": " + e.message);
  }
  return s;
}

// The first line: the version, and where the recording starts.
std::optional<RecordingStart> parse_header(const std::string& line, const std::string& path) {
  const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw InputError(path, "line 1: not a JSON object");
  if (!j.contains("flowcave_input_recording") || j["flowcave_input_recording"] != 1) throw InputError(path, "line 1: not a flowcave input recording (version 1)");
  if (!j.contains("start")) return std::nullopt;
  try {
    return parse_start(j["start"]);
  } catch (const std::invalid_argument& e) {
    throw InputError(path, std::string("line 1: ") + e.what());
  }
}
}  // namespace

const char* input_source_name(InputSource s) {
  switch (s) {
    case InputSource::SpaceMouse: return "spacemouse";
    case InputSource::Gamepad: return "gamepad";
    case InputSource::DTrack: return "dtrack";
    case InputSource::Wand: return "wand";
    case InputSource::Head: return "head";
    case InputSource::Edit: return "edit";
    case InputSource::Rebuilt: return "rebuilt";
    case InputSource::View: return "view";
    case InputSource::Console: return "console";
    case InputSource::End: return "end";
    default: return "keys";
  }
}

InputRecorder::InputRecorder(std::string path, const std::optional<RecordingStart>& start) : path_(std::move(path)), temporary_(path_ + ".part") {
  std::error_code ec;
  if (const std::filesystem::path folder = std::filesystem::path(path_).parent_path(); !folder.empty()) std::filesystem::create_directories(folder, ec);
  out_.open(temporary_, std::ios::trunc);
  if (!out_) throw std::runtime_error(path_ + ": cannot write the input recording");
  nlohmann::json header{{"flowcave_input_recording", 1}};
  if (start) header["start"] = start_json(*start);
  out_ << header.dump() << "\n";
}

InputRecorder::~InputRecorder() {
  out_.close();
  std::error_code ec;
  std::filesystem::rename(temporary_, path_, ec);
  if (ec) std::fprintf(stderr, "flowcave: %s: cannot finish the input recording (%s); it stays in %s\n", path_.c_str(), ec.message().c_str(), temporary_.c_str());
}

void InputRecorder::record(const InputEvent& e) {
  out_ << nlohmann::json{{"frame", e.frame}, {"time", e.time}, {"source", input_source_name(e.source)}, {"data", binary(e.source) ? to_hex(e.data) : e.data}}.dump() << "\n";
  ++events_;
}

void InputRecorder::end_frame() { out_.flush(); }

InputRecording read_input_recording(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open the input recording");
  InputRecording r;
  std::string line;
  std::size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    if (line_no == 1) {
      r.start = parse_header(line, path);
      continue;
    }
    const std::string where = "line " + std::to_string(line_no);
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object()) throw InputError(path, where + ": not a JSON object");
    try {
      if (!j.contains("frame") || !j["frame"].is_number_unsigned()) throw std::invalid_argument(where + ": /frame: missing or not a frame number");
      if (!j.contains("time") || !j["time"].is_number()) throw std::invalid_argument(where + ": /time: missing or not a number");
      if (!j.contains("source") || !j["source"].is_string()) throw std::invalid_argument(where + ": /source: missing");
      if (!j.contains("data") || !j["data"].is_string()) throw std::invalid_argument(where + ": /data: missing");
      InputEvent e;
      e.frame = j["frame"].get<std::uint64_t>();
      e.time = j["time"].get<double>();
      const std::string s = j["source"].get<std::string>();
      bool known = false;
      for (InputSource k : kSources)
        if (s == input_source_name(k)) e.source = k, known = true;
      if (!known) throw std::invalid_argument(where + ": /source: '" + s + "' is not spacemouse, gamepad, dtrack, keys, wand, head, edit, rebuilt, view, console or end");
      e.data = binary(e.source) ? from_hex(j["data"].get<std::string>(), where + ": /data") : j["data"].get<std::string>();
      if (!r.events.empty() && e.frame < r.events.back().frame) throw std::invalid_argument(where + ": /frame: goes back from " + std::to_string(r.events.back().frame));
      if (r.start && e.frame < r.start->frame) throw std::invalid_argument(where + ": /frame: before the recording's start, frame " + std::to_string(r.start->frame));
      r.events.push_back(std::move(e));
    } catch (const std::invalid_argument& e) {
      throw InputError(path, e.what());
    }
  }
  if (line_no == 0) throw InputError(path, "empty file: not an input recording");
  return r;
}

std::optional<RecordingStart> read_recording_start(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open the input recording");
  std::string line;
  if (!std::getline(in, line)) throw InputError(path, "empty file: not an input recording");
  return parse_header(line, path);
}

}  // namespace fc

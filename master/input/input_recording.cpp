#include "master/input/input_recording.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <nlohmann/json.hpp>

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
    default: return "keys";
  }
}

InputRecorder::InputRecorder(std::string path) : path_(std::move(path)), temporary_(path_ + ".part") {
  std::error_code ec;
  if (const std::filesystem::path folder = std::filesystem::path(path_).parent_path(); !folder.empty()) std::filesystem::create_directories(folder, ec);
  out_.open(temporary_, std::ios::trunc);
  if (!out_) throw std::runtime_error(path_ + ": cannot write the input recording");
  out_ << nlohmann::json{{"flowcave_input_recording", 1}}.dump() << "\n";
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
    const std::string where = "line " + std::to_string(line_no);
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object()) throw InputError(path, where + ": not a JSON object");
    if (line_no == 1) {
      if (!j.contains("flowcave_input_recording") || j["flowcave_input_recording"] != 1) throw InputError(path, where + ": not a flowcave input recording (version 1)");
      continue;
    }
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
      for (InputSource k : {InputSource::SpaceMouse, InputSource::Gamepad, InputSource::DTrack, InputSource::Keys, InputSource::Wand, InputSource::Head,
                            InputSource::Edit, InputSource::Rebuilt, InputSource::View})
        if (s == input_source_name(k)) e.source = k, known = true;
      if (!known) throw std::invalid_argument(where + ": /source: '" + s + "' is not spacemouse, gamepad, dtrack, keys, wand, head, edit, rebuilt or view");
      e.data = binary(e.source) ? from_hex(j["data"].get<std::string>(), where + ": /data") : j["data"].get<std::string>();
      if (!r.events.empty() && e.frame < r.events.back().frame) throw std::invalid_argument(where + ": /frame: goes back from " + std::to_string(r.events.back().frame));
      r.events.push_back(std::move(e));
    } catch (const std::invalid_argument& e) {
      throw InputError(path, e.what());
    }
  }
  if (line_no == 0) throw InputError(path, "empty file: not an input recording");
  return r;
}

}  // namespace fc

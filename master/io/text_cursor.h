#pragma once
// A cursor over a whole text (or mixed text/binary) file that counts lines, for readers whose
// errors must name the line.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "master/io/input_error.h"

namespace fc {

class TextCursor {
 public:
  TextCursor(std::string_view text, std::filesystem::path file) : s_(text), file_(std::move(file)) {}

  std::size_t line() const { return line_; }
  const std::filesystem::path& file() const { return file_; }
  bool at_end() { skip_space(); return pos_ >= s_.size(); }
  std::size_t remaining() const { return s_.size() - pos_; }

  [[noreturn]] void fail(const std::string& message) const { throw InputError(file_, line_, message); }

  // The rest of the current line (without the newline); moves to the next line.
  std::string_view rest_of_line() {
    const std::size_t end = s_.find('\n', pos_);
    const std::size_t stop = end == std::string_view::npos ? s_.size() : end;
    std::string_view r = s_.substr(pos_, stop - pos_);
    if (!r.empty() && r.back() == '\r') r.remove_suffix(1);
    pos_ = end == std::string_view::npos ? s_.size() : end + 1;
    if (end != std::string_view::npos) ++line_;
    return r;
  }

  // The next whitespace-separated token; empty at the end of the file.
  std::string_view token() {
    skip_space();
    const std::size_t b = pos_;
    while (pos_ < s_.size() && !is_space(s_[pos_])) ++pos_;
    return s_.substr(b, pos_ - b);
  }

  std::string_view token_or_fail(const char* what) {
    const std::size_t at_line = line_;
    const std::string_view t = token();
    if (t.empty()) throw InputError(file_, at_line, std::string("unexpected end of file: expected ") + what);
    return t;
  }

  template <class T>
  T number(const char* what) {
    const std::string_view t = token_or_fail(what);
    T v{};
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || end != t.data() + t.size()) {
      fail(std::string("expected ") + what + ", got '" + std::string(t.substr(0, 40)) + "'");
    }
    return v;
  }

  // Moves past the newline that ends the current line (where binary data starts).
  void skip_to_next_line() { rest_of_line(); }

  // Raw bytes at the cursor (binary sections); lines inside are not counted.
  std::string_view raw(std::size_t n, const char* what) {
    if (n > remaining()) {
      fail(std::string("file is truncated: ") + what + " needs " + std::to_string(n) +
           " bytes, only " + std::to_string(remaining()) + " left");
    }
    const std::string_view r = s_.substr(pos_, n);
    pos_ += n;
    return r;
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
  void skip_space() {
    while (pos_ < s_.size() && is_space(s_[pos_])) {
      if (s_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }
  std::string_view s_;
  std::filesystem::path file_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

}  // namespace fc

#pragma once
// Terminal progress for long steps: a redrawn bar on a terminal, a few plain lines otherwise
// (logs stay readable in CI).
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace fc {

class ProgressBar {
 public:
  ProgressBar(std::string label, bool enabled, std::FILE* out = stderr);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void update(std::int64_t done, std::int64_t total);
  void finish();  // ends the bar's line (also done by the destructor)

 private:
  std::string label_;
  bool enabled_;
  std::FILE* out_;
  bool tty_;
  int last_percent_ = -1;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace fc

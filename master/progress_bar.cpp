#include "master/progress_bar.h"

#include <unistd.h>

namespace fc {

ProgressBar::ProgressBar(std::string label, bool enabled, std::FILE* out)
    : label_(std::move(label)), enabled_(enabled), out_(out), tty_(::isatty(::fileno(out)) != 0),
      start_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::update(std::int64_t done, std::int64_t total) {
  if (!enabled_ || total <= 0) return;
  const int percent = int(100 * done / total);
  if (percent == last_percent_) return;
  // Off a terminal: a line per quarter, and nothing for steps over in under a second.
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (!tty_ && (percent / 25 == last_percent_ / 25 || secs < 1.0)) return;
  last_percent_ = percent;
  if (tty_) {
    constexpr int width = 30;
    const int fill = percent * width / 100;
    std::fprintf(out_, "\r%s [%.*s%*s] %3d%%", label_.c_str(), fill, "==============================", width - fill, "", percent);
  } else {
    std::fprintf(out_, "%s: %d%%\n", label_.c_str(), percent);
  }
  std::fflush(out_);
  drawn_ = true;
}

void ProgressBar::finish() {
  if (drawn_ && tty_) std::fprintf(out_, "\n");
  drawn_ = false;
}

}  // namespace fc

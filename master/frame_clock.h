#pragma once
// The master's clock: the time and animation phase every renderer draws (renderers never use
// a clock of their own). Real time by default in windows; a fixed timestep makes recordings and
// headless runs deterministic, frame for frame.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <optional>

namespace fc {

class FrameClock {
 public:
  // `timestep` seconds per frame, or real time when empty; `period` seconds per animation cycle.
  FrameClock(std::optional<double> timestep, double period) : timestep_(timestep), period_(period), start_(std::chrono::steady_clock::now()) {}
  double time(std::uint64_t frame) const {
    if (timestep_) return double(frame) * *timestep_ + offset_;
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  // From now on `frame` is at `time` (a recording played back from where it started). Fixed:
  // the offset is exactly 0 when `time` is the frame's own, so the times are bit for bit the
  // recorded session's.
  void start_at(std::uint64_t frame, double time) {
    if (timestep_) offset_ = time - double(frame) * *timestep_;
    start_ = std::chrono::steady_clock::now() - std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(time));
  }
  float phase(double time) const { return float(std::fmod(time / period_, 1.0)); }
  bool fixed() const { return timestep_.has_value(); }

 private:
  std::optional<double> timestep_;
  double period_;
  std::chrono::steady_clock::time_point start_;
  double offset_ = 0.0;
};

}  // namespace fc

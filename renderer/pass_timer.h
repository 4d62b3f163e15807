#pragma once
// GPU time of a draw's passes (opaque, outlines, transparent), from timestamp queries read
// back only once the GPU has them: timing never stalls a frame. The operator console shows
// them per window.
#include <array>
#include <deque>
#include <vector>

#include "renderer/gl/gl_object.h"

namespace fc {

struct PassTimes {
  double opaque_ms = 0, outlines_ms = 0, transparent_ms = 0, total_ms = 0;
  int draws = 0;  // how many draws these times add up
};

class PassTimer {
 public:
  void begin();           // a draw starts
  void mark(int boundary);  // 1: after the opaque pass, 2: after outlines, 3: the draw's end
  // The draws the GPU has finished since the last call, summed; never waits for the GPU.
  PassTimes take();

 private:
  using Stamps = std::array<GlQuery, 4>;
  std::vector<Stamps> free_;
  std::deque<Stamps> pending_;
  Stamps current_;
  bool open_ = false;
  PassTimes done_;
};

}  // namespace fc

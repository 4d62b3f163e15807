#pragma once
// GPU time per render pass, from GL_TIME_ELAPSED queries read back only once the GPU has them:
// timing never stalls a frame. Each draw takes its queries from a small ring that is refilled
// as results arrive. `bench render`, `run --swap-log` and the operator console report them.
#include <array>
#include <cstddef>
#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "renderer/gl/gl_object.h"

namespace fc {

// The passes of a draw (renderer/passes.h), in the order a frame runs them.
enum class Pass : int {
  Planes,     // exact mode: the triangles' planes (a compute pass)
  Halos,      // line halos (depth, and colour unless invisible)
  Opaque,     // opaque surfaces (and the room panel)
  Lines,      // opaque illuminated lines
  Outlines,   // silhouettes from the normal and depth targets
  Volume,     // the implicit flow volume on its own
  Moments,    // MBOIT pass 1
  Resolve,    // MBOIT pass 2
  Composite,  // MBOIT pass 3
  Blended,    // blended transparency
  Peeling,    // exact transparency: every peeled layer and the final composite
};
inline constexpr std::size_t kPassCount = std::size_t(Pass::Peeling) + 1;
const char* pass_name(Pass p);  // "planes", "halos", ..., as the reports name them

struct PassTimes {
  std::array<double, kPassCount> ms{};  // summed over `draws`
  std::array<int, kPassCount> runs{};   // how often each pass ran in them
  int draws = 0;                        // how many draws these times add up
  double operator[](Pass p) const { return ms[std::size_t(p)]; }
  double total_ms() const {  // the passes' sum
    double sum = 0;
    for (double m : ms) sum += m;
    return sum;
  }
};
// (name, ms) of the passes that ran, in frame order; `per_draw`: divided by the draws.
std::vector<std::pair<std::string, double>> ran_passes(const PassTimes& t, bool per_draw);

class PassTimer {
 public:
  void begin_draw();
  // Times what follows as pass `p`, ending the pass timed before (queries do not nest).
  void begin(Pass p);
  void end();        // the pass timed ends
  void end_draw();   // also ends an open pass
  // The draws the GPU has finished since the last call, summed; never waits for the GPU.
  PassTimes take();

 private:
  struct Draw {
    std::vector<std::pair<Pass, GlQuery>> queries;
  };
  std::vector<GlQuery> free_;
  std::deque<Draw> pending_;
  Draw current_;
  bool drawing_ = false, timing_ = false;
  PassTimes done_;
};

// Times its scope as one pass (nothing when `timer` is null).
class TimedPass {
 public:
  TimedPass(PassTimer* timer, Pass p) : timer_(timer) {
    if (timer_) timer_->begin(p);
  }
  ~TimedPass() {
    if (timer_) timer_->end();
  }
  TimedPass(const TimedPass&) = delete;
  TimedPass& operator=(const TimedPass&) = delete;

 private:
  PassTimer* timer_;
};

}  // namespace fc

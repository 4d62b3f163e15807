#include "gpu/trace/trace_cpu.h"

namespace fc {

namespace {

// Particles advanced together per thread. Each particle's RK4 step is a chain of dependent
// samples; eight chains in lockstep keep the core busy while each waits on its own.
constexpr int kLanes = 8;

// Traces seeds [begin, end) with kLanes particles in flight, refilling a lane as soon as its
// particle finishes (lines differ greatly in length).
void trace_chunk(const FieldView& f, const TraceConfig& c, Direction direction, const glm::vec3* seeds,
                 const SlotView& slots, std::int64_t begin, std::int64_t end) {
  Particle lanes[kLanes];
  std::int64_t lane_seed[kLanes];
  Particle pending[2];
  int pending_count = 0, pending_at = 0;
  std::int64_t pending_seed = 0, next_seed = begin;
  auto refill = [&](int j) {
    while (pending_at == pending_count) {
      if (next_seed == end) return false;
      pending_seed = next_seed++;
      pending_count = start_seed(f, c, direction, seeds, slots, pending_seed, pending);
      pending_at = 0;
    }
    lanes[j] = pending[pending_at++];
    lane_seed[j] = pending_seed;
    return true;
  };
  int active = 0;
  bool used[kLanes];
  for (int j = 0; j < kLanes; ++j) {
    used[j] = refill(j);
    lanes[j].done = !used[j];
    active += used[j];
  }
  while (active > 0) {
    if (c.integrator == Integrator::Rk4) {
      switch (c.frame) {
        case FrameMode::None: advance_rk4<kLanes, FrameMode::None>(f, c, lanes); break;
        case FrameMode::Linearized: advance_rk4<kLanes, FrameMode::Linearized>(f, c, lanes); break;
        case FrameMode::Companion: advance_rk4<kLanes, FrameMode::Companion>(f, c, lanes); break;
      }
    } else {
      for (Particle& s : lanes) advance_rk45(f, c, s);
    }
    for (int j = 0; j < kLanes; ++j) {
      if (!used[j] || !lanes[j].done) continue;
      finish_particle(slots, lane_seed[j], lanes[j]);
      if (!refill(j)) {
        used[j] = false;
        --active;
      }
    }
  }
}

}  // namespace

void trace_seeds_cpu(const Backend& backend, const FieldView& field, const TraceConfig& config,
                     Direction direction, const glm::vec3* seeds, std::int64_t count,
                     const SlotView& slots, const ProgressFn& progress, TraceForm form) {
  backend.pool().run(
      count, 512,
      [&](std::int64_t begin, std::int64_t end) {
        if (form == TraceForm::Lanes) return trace_chunk(field, config, direction, seeds, slots, begin, end);
        for (std::int64_t i = begin; i < end; ++i) trace_one_seed(field, config, direction, seeds, slots, i);
      },
      progress);
}

}  // namespace fc

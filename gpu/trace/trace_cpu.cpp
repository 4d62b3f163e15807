#include "gpu/trace/trace_cpu.h"

namespace fc {

void trace_seeds_cpu(const Backend& backend, const FieldView& field, const TraceConfig& config,
                     Direction direction, const glm::vec3* seeds, std::int64_t count,
                     const SlotView& slots, const ProgressFn& progress) {
  parallel_for(
      backend, count, 16,
      [=](std::int64_t i) { trace_one_seed(field, config, direction, seeds, slots, i); },
      progress);
}

}  // namespace fc

#pragma once
// Backend launchers for tracing: each runs trace_one_seed for every seed.
#include "gpu/backend/backend.h"
#include "gpu/trace/trace_kernels.h"

namespace fc {

void trace_seeds_cpu(const Backend& backend, const FieldView& field, const TraceConfig& config,
                     Direction direction, const glm::vec3* seeds, std::int64_t count,
                     const SlotView& slots, const ProgressFn& progress);

}  // namespace fc

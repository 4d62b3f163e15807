#pragma once
// Backend launchers for tracing: the element functions of gpu/trace/trace_kernels.h for every
// seed, in lockstep lanes or in the plain per-seed form.
#include "gpu/backend/backend.h"
#include "gpu/trace/trace_kernels.h"

namespace fc {

void trace_seeds_cpu(const Backend& backend, const FieldView& field, const TraceConfig& config,
                     Direction direction, const glm::vec3* seeds, std::int64_t count,
                     const SlotView& slots, const ProgressFn& progress, TraceForm form = TraceForm::Lanes);

}  // namespace fc

#include "core/trace_params.h"

namespace fc {

const char* to_string(StopReason r) {
  switch (r) {
    case StopReason::Seed: return "seed";
    case StopReason::Boundary: return "boundary";
    case StopReason::MaxSteps: return "max_steps";
    case StopReason::MaxLength: return "max_length";
    case StopReason::CriticalPoint: return "critical_point";
    case StopReason::InvalidField: return "invalid_field";
  }
  return "unknown";
}

}  // namespace fc

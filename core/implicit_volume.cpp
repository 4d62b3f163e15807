#include "core/implicit_volume.h"

namespace fc {

const char* implicit_flag_name(ImplicitFlag flag) {
  switch (flag) {
    case ImplicitFlag::Terminated: return "terminated";
    case ImplicitFlag::CriticalPoint: return "critical point";
    case ImplicitFlag::TimeLimit: return "time limit";
    case ImplicitFlag::LeftDomain: return "left the domain";
    case ImplicitFlag::InvalidField: return "invalid field";
    case ImplicitFlag::Outside: return "outside the field";
  }
  return "unknown";
}

}  // namespace fc

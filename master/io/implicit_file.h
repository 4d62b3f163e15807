#pragma once
// An implicit flow volume as VTK XML image data (.vti) that ParaView opens: point arrays f
// (UInt8, the termination surface's id, 255 none), u and v (Float32, 0..1 on the surface), t
// (Float32, the advection time), flag (UInt8, 0 terminated, else why not: core/implicit_volume.h)
// and, when computed, max_speed and mean_NAME (Float32: the time-weighted mean of the scalar NAME
// along the path).
#include <filesystem>

#include "core/implicit_volume.h"

namespace fc {

void write_implicit_vti(const std::filesystem::path& path, const ImplicitVolume& volume);

}  // namespace fc

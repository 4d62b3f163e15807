#pragma once
// Wavefront OBJ line records: `v x y z` and `l i j k ...` (1-based or negative relative
// indices, `i/vt` forms accepted). Other records are ignored.
#include <filesystem>

#include "core/line_set.h"

namespace fc {

LineSet read_obj_lines(const std::filesystem::path& path);  // throws InputError (file:line)

}  // namespace fc

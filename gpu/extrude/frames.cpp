#include "gpu/extrude/frames.h"

#include <cmath>
#include <stdexcept>

#include "gpu/extrude/frames_kernels.h"

namespace fc {

void check_frame_source(const LineSet& lines, FrameSource source) {
  if (source == FrameSource::Traced && lines.normals.empty()) {
    throw std::invalid_argument("traced frames need line normals: trace with --frame linearized or companion");
  }
}

LineFrames compute_frames(const LineSet& lines, FrameSource source, const Backend& backend) {
  validate(lines);
  check_frame_source(lines, source);
  const std::size_t nv = lines.vertex_count();
  LineFrames f;
  f.tangents.resize(nv);
  f.normals.resize(nv);
  f.binormals.resize(nv);
  const bool traced = source == FrameSource::Traced;
  parallel_for(backend, std::int64_t(lines.line_count()), 16, [&](std::int64_t l) {
    const std::uint32_t b = lines.offsets[l];
    line_frames(lines.positions.data() + b, traced ? lines.normals.data() + b : nullptr, int(lines.line_size(std::size_t(l))), f.tangents.data() + b,
                f.normals.data() + b, f.binormals.data() + b);
  });
  return f;
}

}  // namespace fc

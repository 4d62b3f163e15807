# Compute stages: per-element functions (usable on host and device) plus the CPU backend that
# runs them on all cores. The CUDA backend has its own issue and plugs in beside *_cpu.cpp.
add_library(fc_gpu STATIC
  backend/backend.cpp
  backend/thread_pool.cpp
  seed/seeding.cpp
  trace/trace.cpp
  trace/trace_cpu.cpp
  attributes/curve_attributes.cpp
  attributes/feature_selection.cpp
  filter/filter_lines.cpp
  distance/traveled_distance.cpp
  extrude/extrude.cpp
  extrude/frames.cpp
  ao/line_ao.cpp
  lines/line_geometry.cpp
  implicit/implicit_flow.cpp
  implicit/interval_volume.cpp
)
target_link_libraries(fc_gpu PUBLIC fc_core Threads::Threads)

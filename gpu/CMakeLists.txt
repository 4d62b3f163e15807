# Compute stages: per-element functions (usable on host and device) plus the CPU backend that
# runs them on all cores, and, where nvcc is found, the CUDA backend that launches the same
# element functions on a GPU (cuda/).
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
  mesh/mesh_chunks.cpp
  ao/line_ao.cpp
  lines/line_geometry.cpp
  implicit/implicit_flow.cpp
  implicit/interval_volume.cpp
)
target_link_libraries(fc_gpu PUBLIC fc_core Threads::Threads)

if(FLOWCAVE_CUDA)
  add_library(fc_cuda STATIC
    cuda/attributes_cuda.cu
    cuda/cuda_context.cu
    cuda/distance_cuda.cu
    cuda/extrude_cuda.cu
    cuda/filter_cuda.cu
    cuda/implicit_cuda.cu
    cuda/line_ao_cuda.cu
    cuda/trace_cuda.cu
  )
  target_include_directories(fc_cuda PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(fc_cuda PUBLIC glm::glm CUDA::cudart_static)
  # No FMA contraction: the
  # kernels do the CPU's arithmetic in the CPU's order, so both backends trace the same lines.
  # 20012: glm's defaulted members carry annotations nvcc ignores (glm's, not ours).
  target_compile_options(fc_cuda PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr --extended-lambda --fmad=false
                         -diag-suppress 20012 -Werror all-warnings>)
  target_link_libraries(fc_gpu PRIVATE fc_cuda)
  target_compile_definitions(fc_gpu PUBLIC FLOWCAVE_HAS_CUDA=1)
endif()

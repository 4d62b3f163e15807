# Plain data shared by every part of flowcave. Depends on GLM only.
add_library(fc_core STATIC
  bytes.cpp
  line_filter.cpp
  longitudinal_kernel.cpp
  trace_params.cpp
  colormap.cpp
  distance_table.cpp
  moment_oit.cpp
  scene.cpp
  scene_style.cpp
  illuminated_lines.cpp
  glyph.cpp
  implicit_volume.cpp
  inflow_texture.cpp
  volume_look.cpp
  line_set.cpp
  value_range.cpp
  mesh.cpp
  serialize.cpp
  vector_field.cpp
)
target_include_directories(fc_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fc_core PUBLIC glm::glm)

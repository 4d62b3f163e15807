# The renderer: GL 4.5 contexts, GPU resources, passes, capture. Never includes gpu/ or master/.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
find_package(OpenEXR 3 REQUIRED)
find_package(PNG REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(Freetype REQUIRED)
add_library(fc_renderer STATIC
  gl/headless_context.cpp
  gl/program.cpp
  gl/window_context.cpp
  blended_pass.cpp
  channel_frustum.cpp
  depth_peeling_pass.cpp
  display_frame.cpp
  display_threads.cpp
  frame_targets.cpp
  font_atlas.cpp
  frustum_split.cpp
  gui_pass.cpp
  legend_layout.cpp
  legend_pass.cpp
  pass_state.cpp
  pass_timer.cpp
  image.cpp
  line_pass.cpp
  line_buffers.cpp
  material_textures.cpp
  mboit_pass.cpp
  opaque_pass.cpp
  volume_buffers.cpp
  volume_pass.cpp
  outline_pass.cpp
  renderer.cpp
  room_panel_pass.cpp
  simulator_view.cpp
  surface_buffers.cpp
  draw_runs.cpp
  view.cpp
)
target_link_libraries(fc_renderer PUBLIC fc_core fc_config fc_shaders PkgConfig::EPOXY OpenEXR::OpenEXR PNG::PNG glfw Freetype::Freetype)

# The operator console: Dear ImGui panels that produce scene edits and show the session's
# state. Depends on the scene model only: it neither draws with GL (renderer/gui_pass draws
# its plain draw lists) nor includes the master (the flowcave executable feeds it the state).
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(fc_console STATIC
  console.cpp
  panels/appearance_panel.cpp
  panels/colour_panel.cpp
  panels/data_panel.cpp
  panels/filters_panel.cpp
  panels/glyphs_panel.cpp
  panels/seeds_panel.cpp
  panels/tracing_panel.cpp
  panels/view_panel.cpp
  panels/volume_panel.cpp
  room_panel.cpp
)
target_link_libraries(fc_console PUBLIC fc_config fc_core PRIVATE PkgConfig::IMGUI)

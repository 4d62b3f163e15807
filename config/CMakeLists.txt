# The scene and display models: parsing and validation of configuration files (plain data out).
add_library(fc_config STATIC
  display.cpp
  glyph_json.cpp
  implicit_spec.cpp
  paraview_preset.cpp
  scene_spec.cpp
  input_config.cpp
)
target_link_libraries(fc_config PUBLIC fc_core nlohmann_json::nlohmann_json)

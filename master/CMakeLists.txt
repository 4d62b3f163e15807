# The master: readers and writers, analytic fields, the stages, the session and its transport.
# It never includes renderer/: the flowcave executable is the one place that links both.
add_subdirectory(fields)
add_library(fc_master STATIC
  input/desktop_controls.cpp
  input/dtrack.cpp
  input/line_picking.cpp
  input/navigation.cpp
  input/hid_devices.cpp
  input/input_recording.cpp
  input/input_session.cpp
  input/hid_reports.cpp
  io/base64.cpp
  io/field_file.cpp
  io/field_samples.cpp
  io/file_bytes.cpp
  io/obj_lines.cpp
  io/raw_field.cpp
  io/read_limits.cpp
  io/seed_file.cpp
  io/vti.cpp
  io/implicit_file.cpp
  io/image_file.cpp
  inflow_textures.cpp
  io/vtk_legacy.cpp
  built_scene.cpp
  progress_bar.cpp
  scene_cache.cpp
  scene_file.cpp
  scene_pipeline.cpp
  session/control_port.cpp
  session/edit_script.cpp
  session/run_navigation.cpp
  session/scene_builder.cpp
  session/session.cpp
  trace_job.cpp
  transport/frame_transport.cpp
  transport/mpi_session.cpp
)
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(PkgConfig REQUIRED)
find_package(OpenEXR 3 REQUIRED)
find_package(PNG REQUIRED)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
pkg_check_modules(HIDAPI REQUIRED IMPORTED_TARGET hidapi-hidraw)
target_link_libraries(fc_master PUBLIC fc_gpu fc_fields fc_config fc_core nlohmann_json::nlohmann_json pugixml::pugixml ZLIB::ZLIB
                      MPI::MPI_CXX PkgConfig::LZ4 PkgConfig::HIDAPI OpenEXR::OpenEXR PNG::PNG)

# Command-line options that fill a scene spec, shared by the commands and the benchmarks.
add_library(fc_cli STATIC
  cli/backend_options.cpp
  cli/mesh_source.cpp
  cli/scene_source.cpp
  cli/trace_options.cpp
)
target_link_libraries(fc_cli PUBLIC fc_master CLI11::CLI11)

# The one place that links the master and the renderer together.
add_executable(flowcave
  cli/main.cpp
  cli/check_frustum_command.cpp
  cli/compare_command.cpp
  cli/implicit_command.cpp
  cli/console_driver.cpp
  cli/extrude_command.cpp
  cli/render_command.cpp
  cli/run_command.cpp
  cli/scene_command.cpp
  cli/trace_command.cpp
)
target_link_libraries(flowcave PRIVATE fc_bench fc_cli fc_master fc_renderer fc_console CLI11::CLI11)

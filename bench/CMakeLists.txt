# The benchmarks (`flowcave bench NAME`, JSON lines out), linked into the flowcave executable;
# peers/ holds the scripts that time other tools on the same work.
add_library(fc_bench STATIC
  bench_ao.cpp
  bench_broadcast.cpp
  bench_channels.cpp
  bench_command.cpp
  bench_edits.cpp
  bench_input.cpp
  bench_implicit.cpp
  bench_scenes.cpp
)
target_link_libraries(fc_bench PUBLIC fc_cli fc_master fc_renderer CLI11::CLI11)
add_subdirectory(stages)

# The stages' benchmark for CPU and CUDA side by side (stage_bench.cpp): needs only core/, gpu/
# and the analytic fields, so it builds in FLOWCAVE_STAGES_ONLY mode too.
add_executable(flowcave_stage_bench stage_bench.cpp ${PROJECT_SOURCE_DIR}/bench/bench_scenes.cpp)
target_link_libraries(flowcave_stage_bench PRIVATE fc_gpu fc_fields)

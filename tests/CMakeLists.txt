include(GoogleTest)

add_executable(flowcave_tests
  config/test_display.cpp
  config/test_glyph_json.cpp
  config/test_scene_spec.cpp
  console/test_console.cpp
  renderer/test_channel_frustum.cpp
  renderer/test_stereo.cpp
  renderer/test_legend.cpp
  renderer/test_shipped_scenes.cpp
  renderer/test_display_threads.cpp
  core/test_glyph.cpp
  core/test_inflow_texture.cpp
  core/test_volume_look.cpp
  core/test_illuminated_lines.cpp
  core/test_line_set.cpp
  core/test_value_range.cpp
  core/test_moment_oit.cpp
  core/test_pulse.cpp
  core/test_serialize.cpp
  core/test_vector_field.cpp
  core/test_volumetric_opacity.cpp
  gpu/test_backend.cpp
  gpu/test_curve_attributes.cpp
  gpu/test_extrude.cpp
  gpu/test_mesh_chunks.cpp
  gpu/test_line_ao.cpp
  gpu/test_feature_selection.cpp
  gpu/test_filter_lines.cpp
  gpu/test_seeding.cpp
  gpu/test_thread_pool.cpp
  gpu/test_traveled_distance.cpp
  gpu/test_trace.cpp
  gpu/test_implicit_flow.cpp
  gpu/test_interval_volume.cpp
  master/test_scene_cache.cpp
  master/test_frame_clock.cpp
  master/test_input.cpp
  master/test_scene_pipeline.cpp
  master/test_scene_builder.cpp
  master/test_session.cpp
  master/test_field_readers.cpp
  master/test_line_files.cpp
  master/test_malformed_inputs.cpp
  master/test_hostile_inputs.cpp
  fuzz/test_fuzz_inputs.cpp
  renderer/test_renderer.cpp
  renderer/test_illuminated_lines.cpp
  renderer/test_moment_passes.cpp
  renderer/test_tiles.cpp
  renderer/test_gui_pass.cpp
  renderer/test_pass_timer.cpp
  renderer/test_culling.cpp
)
target_link_libraries(flowcave_tests PRIVATE fc_master fc_renderer fc_console GTest::gtest GTest::gtest_main)
target_compile_definitions(flowcave_tests PRIVATE
  FC_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  FC_TEST_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
gtest_discover_tests(flowcave_tests DISCOVERY_TIMEOUT 60)

# The command line, as a user types it: clear errors for bad options, a working trace and bench.
set(fc $<TARGET_FILE:flowcave>)
set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch)
file(MAKE_DIRECTORY ${scratch})
add_test(NAME cli.help COMMAND ${fc} trace --help)
set_tests_properties(cli.help PROPERTIES PASS_REGULAR_EXPRESSION "--max-steps")
add_test(NAME cli.unknown_option COMMAND ${fc} trace --bogus)
set_tests_properties(cli.unknown_option PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.unknown_option_message COMMAND ${fc} trace --bogus)
set_tests_properties(cli.unknown_option_message PROPERTIES PASS_REGULAR_EXPRESSION "bogus")
add_test(NAME cli.bad_dims COMMAND ${fc} trace --dims 1x2)
set_tests_properties(cli.bad_dims PROPERTIES PASS_REGULAR_EXPRESSION "--dims.*NXxNYxNZ")
add_test(NAME cli.bad_enum COMMAND ${fc} trace --integrator euler)
set_tests_properties(cli.bad_enum PROPERTIES PASS_REGULAR_EXPRESSION "'euler' is not one of: rk4, rk45")
add_test(NAME cli.missing_field COMMAND ${fc} trace --field ${scratch}/no_such_field.vti)
set_tests_properties(cli.missing_field PROPERTIES PASS_REGULAR_EXPRESSION "no such file, and not a built-in field")
add_test(NAME cli.bad_filter COMMAND ${fc} trace --filter "length=3")
set_tests_properties(cli.bad_filter PROPERTIES PASS_REGULAR_EXPRESSION "no comparison operator")
add_test(NAME cli.trace_tornado COMMAND ${fc} trace --field tornado --dims 32 --seeds 50 --max-steps 100 -q
         --filter length>=0.01 -o ${scratch}/cli_tornado.vtk)
set_tests_properties(cli.trace_tornado PROPERTIES PASS_REGULAR_EXPRESSION "traced 50 seeds -> [0-9]+ lines")
add_test(NAME cli.bench_trace COMMAND ${fc} bench trace --field abc --dims 16 --seeds 20 --max-steps 50 --runs 1)
set_tests_properties(cli.bench_trace PROPERTIES PASS_REGULAR_EXPRESSION "\"vertices_per_s\"")
add_test(NAME cli.bench_distance_table COMMAND ${fc} bench distance-table --size 16 --intermediates 3 --vertices 8 --runs 1)
set_tests_properties(cli.bench_distance_table PROPERTIES PASS_REGULAR_EXPRESSION "\"bench\":\"distance_table_morph_stack\"")
add_test(NAME cli.bench_extrude COMMAND ${fc} bench extrude --glyph-vertices 8 --runs 1)
set_tests_properties(cli.bench_extrude PROPERTIES PASS_REGULAR_EXPRESSION "\"bench\":\"extrude_dense_circle_to_ribbon\"")
add_test(NAME cli.extrude_scene COMMAND ${fc} extrude --field tornado --dims 24 --seeds 20 --max-steps 60
         --scene ${PROJECT_SOURCE_DIR}/config/scenes/tornado_ribbons.json -o ${scratch}/cli_mesh.vtk)
set_tests_properties(cli.extrude_scene PROPERTIES PASS_REGULAR_EXPRESSION "extruded 20 lines .* triangles")
add_test(NAME cli.extrude_bad_glyph COMMAND ${fc} extrude --glyph blob)
set_tests_properties(cli.extrude_bad_glyph PROPERTIES PASS_REGULAR_EXPRESSION "unknown shape 'blob'")
# --filter keeps file lines as it keeps traced ones, and names an unknown attribute.
add_test(NAME cli.extrude_file_lines_filtered COMMAND ${fc} extrude --lines ${PROJECT_SOURCE_DIR}/tests/data/lines_ascii.vtk --filter length>=1.5
         -o ${scratch}/cli_filtered_mesh.vtk)
set_tests_properties(cli.extrude_file_lines_filtered PROPERTIES PASS_REGULAR_EXPRESSION "extruded 1 lines \\(3 vertices\\)")
add_test(NAME cli.extrude_file_lines_unknown_filter COMMAND ${fc} extrude --lines ${PROJECT_SOURCE_DIR}/tests/data/lines_ascii.vtk --filter bogus>=1
         -o ${scratch}/cli_filtered_mesh_bad.vtk)
set_tests_properties(cli.extrude_file_lines_unknown_filter PROPERTIES PASS_REGULAR_EXPRESSION "filter on 'bogus': no such line attribute")
# A field with masked (NaN) samples traces, says how many there are, and --nan-as-zero reads them as zero.
add_test(NAME cli.trace_masked_field COMMAND bash -c
         "printf '# vtk DataFile Version 3.0\\nmasked\\nASCII\\nDATASET STRUCTURED_POINTS\\nDIMENSIONS 3 2 2\\nPOINT_DATA 12\\nVECTORS v float\\n1 0 0 1 0 0 nan nan nan 1 0 0 1 0 0 nan 0 0\\n1 0 0 1 0 0 nan nan nan 1 0 0 1 0 0 nan nan nan\\n' > '${scratch}/masked.vtk' && '$<TARGET_FILE:flowcave>' trace --field '${scratch}/masked.vtk' --seeds 4 -q -o '${scratch}/masked_lines.vtk' 2>&1 && '$<TARGET_FILE:flowcave>' trace --field '${scratch}/masked.vtk' --nan-as-zero --seeds 4 -q -o '${scratch}/masked_zero.vtk' 2>&1")
set_tests_properties(cli.trace_masked_field PROPERTIES PASS_REGULAR_EXPRESSION
                     "masked.vtk: 4 of 12 samples \\(33.33 %\\) are NaN: masked, lines stop there.*traced 4 seeds.*traced 4 seeds")
set_tests_properties(cli.trace_masked_field PROPERTIES FAIL_REGULAR_EXPRESSION "are NaN.*are NaN")
add_test(NAME cli.render_tornado COMMAND ${fc} render --window no --field tornado --dims 24 --seeds 30 --max-steps 80
         --scene ${PROJECT_SOURCE_DIR}/config/scenes/tornado_ribbons.json --width 160 --height 120 --out ${scratch}/cli_render)
set_tests_properties(cli.render_tornado PROPERTIES PASS_REGULAR_EXPRESSION "rendered [0-9]+ triangles, 1 frame at 160x120 headless")
# A window needs a display: the test runs one under Xvfb (installed by scripts/install-deps.sh).
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME cli.render_window COMMAND ${XVFB_RUN} -a ${fc} render --field tornado --dims 24 --seeds 20 --max-steps 60
           --width 160 --height 120 --window yes --frames 3 --out ${scratch}/cli_window)
  set_tests_properties(cli.render_window PROPERTIES PASS_REGULAR_EXPRESSION "3 frames at 160x120 in a window")
endif()
add_test(NAME cli.render_no_display COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY
         ${fc} render --field tornado --dims 24 --seeds 20 --max-steps 60 --width 64 --height 48 --out ${scratch}/cli_nodisplay)
set_tests_properties(cli.render_no_display PROPERTIES PASS_REGULAR_EXPRESSION "no display.*rendering headless with EGL")
add_test(NAME cli.render_volumetric COMMAND ${fc} render --window no --field tornado --dims 24 --seeds 20 --max-steps 60
         --scene ${PROJECT_SOURCE_DIR}/config/scenes/tornado_ribbons.json --sigma 100 --width 96 --height 72 --out ${scratch}/cli_vol)
set_tests_properties(cli.render_volumetric PROPERTIES PASS_REGULAR_EXPRESSION "1 frame at 96x72 headless")
add_test(NAME cli.run_console_headless COMMAND ${fc} run --display ${PROJECT_SOURCE_DIR}/config/displays/desktop.json --console --console-panel glyphs
         --window no --frames 2 --dims 16 --seeds 20 --max-steps 40 --scale 0.25 --out ${scratch}/cli_console)
set_tests_properties(cli.run_console_headless PROPERTIES PASS_REGULAR_EXPRESSION "2 frames headless")
add_test(NAME cli.run_console_writes_its_images COMMAND ${CMAKE_COMMAND} -E cat ${scratch}/cli_console/console_frame_0001.png)
set_tests_properties(cli.run_console_writes_its_images PROPERTIES DEPENDS cli.run_console_headless PASS_REGULAR_EXPRESSION "PNG")
add_test(NAME cli.run_console_room_simulated COMMAND ${fc} run --display ${PROJECT_SOURCE_DIR}/config/displays/cave4.json --simulate --console room
         --simulator-size 320x180 --window no --frames 1 --dims 16 --seeds 20 --max-steps 40 --out ${scratch}/cli_console_room)
set_tests_properties(cli.run_console_room_simulated PROPERTIES PASS_REGULAR_EXPRESSION "4 screens, 1 frame headless")
add_test(NAME cli.run_console_room_writes_the_panel COMMAND ${CMAKE_COMMAND} -E cat ${scratch}/cli_console_room/console_frame_0000.png)
set_tests_properties(cli.run_console_room_writes_the_panel PROPERTIES DEPENDS cli.run_console_room_simulated PASS_REGULAR_EXPRESSION "PNG")
add_test(NAME cli.run_console_wall_window_headless COMMAND ${fc} run --display ${PROJECT_SOURCE_DIR}/config/displays/wall3x2.json --scale 0.05 --console
         --window no --frames 1 --dims 16 --seeds 20 --max-steps 40 --out ${scratch}/cli_console_wall)
set_tests_properties(cli.run_console_wall_window_headless PROPERTIES PASS_REGULAR_EXPRESSION "6 windows, 6 eye views, 1 frame headless")
add_test(NAME cli.run_console_bad_mode COMMAND ${fc} run --display ${PROJECT_SOURCE_DIR}/config/displays/desktop.json --console sideways --window no)
set_tests_properties(cli.run_console_bad_mode PROPERTIES PASS_REGULAR_EXPRESSION "--console: \"sideways\" is not auto, overlay, window or room")
add_test(NAME cli.run_console_bad_panel COMMAND ${fc} run --display ${PROJECT_SOURCE_DIR}/config/displays/desktop.json --console --console-panel sound
         --window no --dims 16 --seeds 5 --max-steps 10)
set_tests_properties(cli.run_console_bad_panel PROPERTIES PASS_REGULAR_EXPRESSION "--console-panel: \"sound\" is not one of")
add_test(NAME cli.bench_render COMMAND ${fc} bench render --width 64 --height 48 --seeds 10 --max-steps 40 --runs 1)
set_tests_properties(cli.bench_render PROPERTIES PASS_REGULAR_EXPRESSION "\"mode\":\"mboit4\"")
add_test(NAME cli.render_outlines COMMAND ${fc} render --window no --field tornado --dims 24 --seeds 20 --max-steps 60
         --outlines --width 96 --height 72 --out ${scratch}/cli_outlines)
set_tests_properties(cli.render_outlines PROPERTIES PASS_REGULAR_EXPRESSION "1 frame at 96x72 headless")
add_test(NAME cli.render_demo_scene COMMAND ${fc} render --window no --field tornado --dims 24 --seeds 30 --max-steps 80
         --scene ${PROJECT_SOURCE_DIR}/config/scenes/tornado_demo.json --focus "length>=0.2" --moments 8 --depth
         --width 96 --height 72 --out ${scratch}/cli_demo)
set_tests_properties(cli.render_demo_scene PROPERTIES PASS_REGULAR_EXPRESSION "1 frame at 96x72 headless")
add_test(NAME cli.render_bad_moments COMMAND ${fc} render --window no --moments 5)
set_tests_properties(cli.render_bad_moments PROPERTIES PASS_REGULAR_EXPRESSION "--moments: 5 not in")
add_test(NAME cli.render_bad_focus COMMAND ${fc} render --window no --field tornado --dims 16 --seeds 5 --max-steps 20
         --focus "speed>=1" --out ${scratch}/cli_bad_focus)
set_tests_properties(cli.render_bad_focus PROPERTIES PASS_REGULAR_EXPRESSION "focus: .*speed")
# Frustum-split consistency on the 3x2 wall: opaque with outlines, MBOIT and exact transparency
# over opaque focus lines; without the guard band the outlines at tile borders differ and the
# check fails (so it can fail).
set(check_scene --field tornado --dims 32 --seeds 120 --max-steps 150 --display ${PROJECT_SOURCE_DIR}/config/displays/wall3x2.json
    --tile-resolution 160x90)
add_test(NAME cli.check_frustum_outlines COMMAND ${fc} check-frustum ${check_scene} --outlines)
add_test(NAME cli.check_frustum_mboit COMMAND ${fc} check-frustum ${check_scene} --outlines --sigma 60 --focus "length>=0.3")
add_test(NAME cli.check_frustum_exact COMMAND ${fc} check-frustum ${check_scene} --outlines --sigma 60 --focus "length>=0.3" --transparency exact)
set_tests_properties(cli.check_frustum_outlines cli.check_frustum_mboit cli.check_frustum_exact PROPERTIES
                     PASS_REGULAR_EXPRESSION "\"passes\":true")
# The legend in the wall's corner crosses a tile border (90-pixel rows): every tile draws its part.
add_test(NAME cli.check_frustum_legend COMMAND ${fc} check-frustum ${check_scene} --outlines --legend --range 0.05 0.25)
set_tests_properties(cli.check_frustum_legend PROPERTIES PASS_REGULAR_EXPRESSION "\"passes\":true")
add_test(NAME cli.render_reports_the_colour_range COMMAND ${fc} render --window no --field tornado --dims 16 --seeds 20 --max-steps 40
         --width 96 --height 72 --legend --out ${scratch}/cli_legend)
set_tests_properties(cli.render_reports_the_colour_range PROPERTIES PASS_REGULAR_EXPRESSION
                     "colour: velocity_magnitude over [0-9.e-]+ \\.\\. [0-9.e-]+ \\(1st to 99th percentile of")
add_test(NAME cli.render_fixed_range COMMAND ${fc} render --window no --field tornado --dims 16 --seeds 20 --max-steps 40
         --width 96 --height 72 --range 0 1 --out ${scratch}/cli_range)
set_tests_properties(cli.render_fixed_range PROPERTIES PASS_REGULAR_EXPRESSION "colour: velocity_magnitude over 0 \\.\\. 1 \\(the scene's range")
add_test(NAME cli.render_bad_range COMMAND ${fc} render --window no --range 1 0)
set_tests_properties(cli.render_bad_range PROPERTIES PASS_REGULAR_EXPRESSION "--range: must be LO HI with LO < HI")
add_test(NAME cli.check_frustum_without_guard_band_fails COMMAND ${fc} check-frustum ${check_scene} --outlines --no-guard-band)
set_tests_properties(cli.check_frustum_without_guard_band_fails PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.check_frustum_without_guard_band_says_so COMMAND ${fc} check-frustum ${check_scene} --outlines --no-guard-band)
set_tests_properties(cli.check_frustum_without_guard_band_says_so PROPERTIES PASS_REGULAR_EXPRESSION "\"passes\":false")
# At full resolution: the shipped 3 x 2 wall (6 tiles of 1920 x 1080) and a 4 x 3 wall turned
# 30 degrees, tilted 10, with bezels of four widths and odd tiles (481 x 271). Tiles draw in
# exact mode (renderer/view.h), so every pixel matches the whole wall's.
set(full_scene --field tornado --dims 32 --seeds 120 --max-steps 150)
set(turned ${PROJECT_SOURCE_DIR}/tests/data/wall4x3_turned.json)
set(wall3x2 ${PROJECT_SOURCE_DIR}/config/displays/wall3x2.json)
# A check-frustum test that passes when the stitched tiles match the whole wall.
function(add_frustum_check name)
  add_test(NAME cli.check_frustum_${name} COMMAND ${fc} check-frustum ${ARGN})
  set_tests_properties(cli.check_frustum_${name} PROPERTIES PASS_REGULAR_EXPRESSION "\"passes\":true" TIMEOUT 300)
endfunction()
set(full_res_checks
    "wall3x2_mboit_outlines_focus|${wall3x2}|--outlines --sigma 60 --focus length>=0.3"
    "wall3x2_mboit8|${wall3x2}|--sigma 60 --moments 8"
    "wall3x2_lines_halos|${wall3x2}|--illuminated --halo opaque --outlines"
    "turned_outlines|${turned}|--outlines"
    "turned_mboit4|${turned}|--sigma 60"
    "turned_mboit6|${turned}|--sigma 60 --moments 6"
    "turned_trigonometric8|${turned}|--sigma 60 --moments 8 --trigonometric"
    "turned_exact_peeling_focus|${turned}|--outlines --sigma 60 --focus length>=0.3 --transparency exact"
    "turned_transparent_lines_colored_halos|${turned}|--illuminated --halo colored --transparency mboit")
foreach(check ${full_res_checks})
  string(REPLACE "|" ";" parts "${check}")
  list(GET parts 0 name)
  list(GET parts 1 wall)
  list(GET parts 2 options)
  separate_arguments(options)
  add_frustum_check(full_${name} ${full_scene} --display ${wall} ${options})
endforeach()
# With implicit flow volumes (the rays are each pixel's of the whole image, its samples anchored
# in the world): alone, with exact transparency; inside an MBOIT stream tube whose stripes need
# derivatives (a tile at an odd offset keeps the whole image's 2 x 2 quads); with the animated
# dual texture. The turned wall's odd tiles put them at odd offsets.
set(scenes ${PROJECT_SOURCE_DIR}/config/scenes)
add_frustum_check(implicit_volume_exact --scene ${scenes}/tornado_implicit_box.json --display ${turned} --tile-resolution 161x91 --transparency exact)
add_frustum_check(implicit_stream_tube_stripes --scene ${scenes}/stream_surfaces.json --display ${turned} --tile-resolution 161x91)
add_frustum_check(implicit_dual_texture --scene ${scenes}/dual_texture.json --display ${wall3x2} --tile-resolution 160x90)
add_test(NAME cli.check_frustum_needs_a_wall COMMAND ${fc} check-frustum --display ${PROJECT_SOURCE_DIR}/config/displays/cave4.json)
set_tests_properties(cli.check_frustum_needs_a_wall PROPERTIES PASS_REGULAR_EXPRESSION "needs a display with a \"wall\"")
add_test(NAME cli.check_frustum_bad_display COMMAND ${fc} check-frustum --display ${scratch}/no_such_display.json)
set_tests_properties(cli.check_frustum_bad_display PROPERTIES PASS_REGULAR_EXPRESSION "no_such_display.json: /: cannot open")
# flowcave run: a CAVE headless (4 windows, quad-buffered stereo: 8 eye views) and in windows
# under Xvfb (one thread and one context per window, swapping together).
set(run_scene --field tornado --dims 24 --seeds 40 --max-steps 80 --scale 0.0625)
add_test(NAME cli.run_cave_headless COMMAND ${fc} run --display ${PROJECT_SOURCE_DIR}/config/displays/cave4.json ${run_scene}
         --window no --frames 2 --channels --out ${scratch}/cli_run_cave --swap-log ${scratch}/cli_run_cave/swaps.jsonl)
set_tests_properties(cli.run_cave_headless PROPERTIES PASS_REGULAR_EXPRESSION "4 windows, 8 eye views, 2 frames headless")
# --swap-log-passes: every window's line carries its GPU time per pass (the CAVE's surfaces are opaque).
add_test(NAME cli.run_swap_log_passes COMMAND sh -c "\"$0\" run --display \"$1\" --field tornado --dims 24 --seeds 40 --max-steps 80 --scale 0.0625 --window no --frames 3 --out \"$2\" --swap-log \"$2/swaps.jsonl\" --swap-log-passes > /dev/null && grep -c '\"gpu_ms\":{\"draws\":2,\"opaque\":' \"$2/swaps.jsonl\" | sed 's/^/lines with gpu_ms: /'"
         ${fc} ${PROJECT_SOURCE_DIR}/config/displays/cave4.json ${scratch}/cli_swap_passes)
set_tests_properties(cli.run_swap_log_passes PROPERTIES PASS_REGULAR_EXPRESSION "lines with gpu_ms: 12")
add_test(NAME cli.run_node_filter COMMAND ${fc} run --display ${PROJECT_SOURCE_DIR}/config/displays/wall3x2.json ${run_scene}
         --window no --node 2 --out ${scratch}/cli_run_node)
set_tests_properties(cli.run_node_filter PROPERTIES PASS_REGULAR_EXPRESSION "2 windows, 2 eye views, 1 frame headless")
add_test(NAME cli.run_bad_display COMMAND ${fc} run --display ${PROJECT_SOURCE_DIR}/config/scenes/tornado_demo.json)
set_tests_properties(cli.run_bad_display PROPERTIES PASS_REGULAR_EXPRESSION "tornado_demo.json: /extrusion: unknown key")
if(XVFB_RUN)
  add_test(NAME cli.run_cave_windows COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" ${fc} run
           --display ${PROJECT_SOURCE_DIR}/config/displays/cave4.json ${run_scene} --window yes --frames 3)
  set_tests_properties(cli.run_cave_windows PROPERTIES PASS_REGULAR_EXPRESSION "4 windows, 8 eye views, 3 frames in windows")
endif()
add_test(NAME cli.bench_channels COMMAND ${fc} bench channels --display ${PROJECT_SOURCE_DIR}/config/displays/cave4.json
         --dims 24 --seeds 20 --max-steps 60 --scale 0.03125 --runs 1)
set_tests_properties(cli.bench_channels PROPERTIES PASS_REGULAR_EXPRESSION "\"channels\":8,")
add_test(NAME cli.run_simulate_headless COMMAND ${fc} run --display ${PROJECT_SOURCE_DIR}/config/displays/cave5.json --simulate
         --window no --dims 24 --seeds 30 --max-steps 60 --simulator-size 320x180 --out ${scratch}/cli_sim)
set_tests_properties(cli.run_simulate_headless PROPERTIES PASS_REGULAR_EXPRESSION "simulated .*cave5.json: 5 screens, 1 frame headless")
if(XVFB_RUN)
  add_test(NAME cli.run_simulate_window COMMAND ${XVFB_RUN} -a ${fc} run --display ${PROJECT_SOURCE_DIR}/config/displays/wall3x2.json
           --simulate --dims 24 --seeds 30 --max-steps 60 --simulator-size 320x180 --frames 3)
  set_tests_properties(cli.run_simulate_window PROPERTIES PASS_REGULAR_EXPRESSION "6 screens, 3 frames in a window")
endif()
string(REPLACE ";" " " run_scene_words "${run_scene}")
# Tracked input: a recorded CAVE session (head, flystick, SpaceMouse) played back twice gives
# the same images; recording a playback gives the same recording again.
add_test(NAME cli.run_playback_is_deterministic COMMAND bash -c
         "set -e; rm -rf '${scratch}/cli_playback'; for k in a b; do '$<TARGET_FILE:flowcave>' run --display '${PROJECT_SOURCE_DIR}/config/displays/cave4_tracked.json' ${run_scene_words} --window no --cache none --playback '${PROJECT_SOURCE_DIR}/tests/data/cave_session.jsonl' --record '${scratch}/cli_playback/'$k'.jsonl' --out '${scratch}/cli_playback/'$k 2>&1; done; '$<TARGET_FILE:flowcave>' compare --tolerance 0 '${scratch}/cli_playback/a/front_frame_0011.png' '${scratch}/cli_playback/b/front_frame_0011.png'; '$<TARGET_FILE:flowcave>' run --display '${PROJECT_SOURCE_DIR}/config/displays/cave4_tracked.json' ${run_scene_words} --window no --cache none --playback '${scratch}/cli_playback/a.jsonl' --record '${scratch}/cli_playback/c.jsonl' --out '${scratch}/cli_playback/c' >/dev/null 2>&1; cmp '${scratch}/cli_playback/a.jsonl' '${scratch}/cli_playback/c.jsonl' && echo recordings-identical")
set_tests_properties(cli.run_playback_is_deterministic PROPERTIES PASS_REGULAR_EXPRESSION "pick: line [0-9]+ of surface 0 .*length [0-9.]+.*12 frames headless.*12 frames headless.*\"passes\":true.*recordings-identical")
add_test(NAME cli.run_playback_bad_file COMMAND ${fc} run --display ${PROJECT_SOURCE_DIR}/config/displays/cave4.json ${run_scene} --window no
         --playback ${PROJECT_SOURCE_DIR}/tests/data/wall3x1.json)
set_tests_properties(cli.run_playback_bad_file PROPERTIES PASS_REGULAR_EXPRESSION "wall3x1.json: line 1: not a JSON object|wall3x1.json: line 1: not a flowcave input recording")
# People walk out of CAVEs: the head behind the front screen (then on it) is said once and the
# session goes on, every channel drawn.
add_test(NAME cli.run_head_walks_out_of_the_cave COMMAND ${fc} run --display ${PROJECT_SOURCE_DIR}/config/displays/cave4.json ${run_scene}
         --window no --cache none --playback ${PROJECT_SOURCE_DIR}/tests/data/head_walks_out.jsonl --out ${scratch}/cli_head_out)
set_tests_properties(cli.run_head_walks_out_of_the_cave PROPERTIES PASS_REGULAR_EXPRESSION
                     "the head is behind screen 'front' \\(-1.000 m in front of it\\).*4 windows, 8 eye views, 4 frames headless")
add_test(NAME cli.bench_input COMMAND ${fc} bench input --display ${PROJECT_SOURCE_DIR}/config/displays/cave4_tracked.json --dims 24 --seeds 40 --max-steps 80 --scale 0.0625 --frames 20 --cache none)
set_tests_properties(cli.bench_input PROPERTIES PASS_REGULAR_EXPRESSION "\"packet_to_swap_ms\":{\"median\":[0-9.]+.*\"tracker_dropped\":0")
# The geometry cache: a second run with the same inputs loads; a damaged cache file is reported
# and recomputed.
add_test(NAME cli.cache_second_run_loads COMMAND bash -c
         "rm -rf '${scratch}/cli_cache' && for i in 1 2; do '$<TARGET_FILE:flowcave>' render --window no --dims 24 --seeds 20 --max-steps 60 --width 32 --height 24 --cache '${scratch}/cli_cache' --out '${scratch}/cli_cache_out' 2>&1; done")
set_tests_properties(cli.cache_second_run_loads PROPERTIES PASS_REGULAR_EXPRESSION "cached the scene in.*loaded the scene from the cache")
# MPI on one machine (oversubscribed): the wall over 3 ranks equals one process's wall.
add_test(NAME mpi.wall_over_three_ranks COMMAND ${PROJECT_SOURCE_DIR}/tests/mpi/wall_over_ranks.sh $<TARGET_FILE:flowcave>
         ${PROJECT_SOURCE_DIR}/tests/data/wall3x1.json ${scratch}/mpi_wall)
set_tests_properties(mpi.wall_over_three_ranks PROPERTIES PASS_REGULAR_EXPRESSION "every tile matches" TIMEOUT 300)
# Live edits (master/session): the 3 x 2 wall with threads and over 3 ranks switches style and
# scenes on the same frames everywhere, and ends where a fresh session with the patched spec is.
add_test(NAME mpi.live_edits_on_the_wall COMMAND ${PROJECT_SOURCE_DIR}/tests/mpi/live_edits.sh $<TARGET_FILE:flowcave>
         ${PROJECT_SOURCE_DIR}/config/displays/wall3x2.json ${scratch}/live_edits)
set_tests_properties(mpi.live_edits_on_the_wall PROPERTIES PASS_REGULAR_EXPRESSION "the last frame equals a fresh session" TIMEOUT 300)
add_test(NAME session.record_playback COMMAND ${PROJECT_SOURCE_DIR}/tests/session/record_playback.sh $<TARGET_FILE:flowcave> ${scratch}/record_edits
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(session.record_playback PROPERTIES PASS_REGULAR_EXPRESSION "played back frame for frame" TIMEOUT 300)
add_test(NAME session.scene_print COMMAND ${PROJECT_SOURCE_DIR}/tests/session/scene_print.sh $<TARGET_FILE:flowcave> ${scratch}/scene_print
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(session.scene_print PROPERTIES PASS_REGULAR_EXPRESSION "printed, read back and printed again the same" TIMEOUT 300)
add_test(NAME session.control_port_with_nc COMMAND ${PROJECT_SOURCE_DIR}/tests/session/control_port.sh $<TARGET_FILE:flowcave> ${scratch}/control_port
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(session.control_port_with_nc PROPERTIES PASS_REGULAR_EXPRESSION "an edit applied and a bad line answered over nc" TIMEOUT 60)
# Values from the command line pass the checks a scene file's do (scene --print always writes a
# file that reads back).
add_test(NAME cli.scene_print_checks_options COMMAND ${fc} scene --print --step -1)
set_tests_properties(cli.scene_print_checks_options PROPERTIES PASS_REGULAR_EXPRESSION "/tracing/step: must be positive")
add_test(NAME cli.bench_edits COMMAND ${fc} bench edits --display ${PROJECT_SOURCE_DIR}/config/displays/desktop.json --scale 0.1 --dims 16
         --seeds 20 --max-steps 40 --runs 1 --cache none)
set_tests_properties(cli.bench_edits PROPERTIES PASS_REGULAR_EXPRESSION "\"kind\":\"render_only\".*\"kind\":\"filter\".*\"kind\":\"glyph\".*\"kind\":\"reseed\".*\"kind\":\"ao\"" TIMEOUT 300)
add_test(NAME mpi.killed_renderer_ends_the_job COMMAND ${PROJECT_SOURCE_DIR}/tests/mpi/killed_rank.sh $<TARGET_FILE:flowcave>
         ${PROJECT_SOURCE_DIR}/tests/data/wall3x1.json ${scratch}/mpi_killed_renderer 1)
set_tests_properties(mpi.killed_renderer_ends_the_job PROPERTIES PASS_REGULAR_EXPRESSION "job ended [0-9]+ s after rank 1 was killed" TIMEOUT 120)
add_test(NAME mpi.killed_master_ends_the_renderers COMMAND ${PROJECT_SOURCE_DIR}/tests/mpi/killed_rank.sh $<TARGET_FILE:flowcave>
         ${PROJECT_SOURCE_DIR}/tests/data/wall3x1.json ${scratch}/mpi_killed_master 0)
set_tests_properties(mpi.killed_master_ends_the_renderers PROPERTIES PASS_REGULAR_EXPRESSION "job ended [0-9]+ s after rank 0 was killed" TIMEOUT 120)
# A stopped rank (SIGSTOP: hung, a stuck driver, a frozen node) ends the job within seconds of
# the display's frame_timeout, named by rank 0; a stopped master is named by the renderers.
add_test(NAME mpi.hung_renderer_ends_the_job COMMAND ${PROJECT_SOURCE_DIR}/tests/mpi/hung_rank.sh $<TARGET_FILE:flowcave>
         ${PROJECT_SOURCE_DIR}/tests/data/wall3x1.json ${scratch}/mpi_hung_renderer 2)
set_tests_properties(mpi.hung_renderer_ends_the_job PROPERTIES PASS_REGULAR_EXPRESSION "job ended [0-9]+ s after rank 2 was stopped" TIMEOUT 150)
add_test(NAME mpi.hung_master_ends_the_renderers COMMAND ${PROJECT_SOURCE_DIR}/tests/mpi/hung_rank.sh $<TARGET_FILE:flowcave>
         ${PROJECT_SOURCE_DIR}/tests/data/wall3x1.json ${scratch}/mpi_hung_master 0)
set_tests_properties(mpi.hung_master_ends_the_renderers PROPERTIES PASS_REGULAR_EXPRESSION "job ended [0-9]+ s after rank 0 was stopped" TIMEOUT 150)
add_test(NAME mpi.bench_broadcast COMMAND bash -c "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 timeout 120 mpirun --oversubscribe -np 2 '$<TARGET_FILE:flowcave>' bench broadcast --sizes 1 --runs 1")
set_tests_properties(mpi.bench_broadcast PROPERTIES PASS_REGULAR_EXPRESSION "\"frame_state_us\"" TIMEOUT 120)
add_test(NAME mpi.mixed_builds_refuse COMMAND ${PROJECT_SOURCE_DIR}/tests/mpi/mixed_builds.sh $<TARGET_FILE:flowcave>
         ${PROJECT_SOURCE_DIR}/tests/data/wall3x1.json)
set_tests_properties(mpi.mixed_builds_refuse PROPERTIES PASS_REGULAR_EXPRESSION "rank 1 runs .*tag other.*do not start together" TIMEOUT 120)
add_test(NAME cli.trace_ao COMMAND ${fc} trace --field tornado --dims 24 --seeds 30 --max-steps 60 --ao --ao-voxels 32 --ao-distance 6
         --ao-subdivisions 1 -q -o ${scratch}/cli_ao.vtk)
set_tests_properties(cli.trace_ao PROPERTIES PASS_REGULAR_EXPRESSION "ambient occlusion of [0-9]+ voxels \\(32\\^3, r 6, 1 subdivisions\\)")
# The implicit flow (implicit-flow-volumes paper §3): uniform flow from the x- face terminates
# everywhere; the shipped whole-box scene; a bad face is refused; the .vti has the five arrays.
add_test(NAME cli.implicit_uniform COMMAND bash -c "'$<TARGET_FILE:flowcave>' implicit --field uniform --field-dims 9 --inflow x- -q -o '${scratch}/implicit_uniform.vti' && grep -c '<DataArray type=\"\\(UInt8\\|Float32\\)\" Name=\"\\(f\\|u\\|v\\|t\\|flag\\)\"' '${scratch}/implicit_uniform.vti'")
set_tests_properties(cli.implicit_uniform PROPERTIES PASS_REGULAR_EXPRESSION "implicit flow of 729 samples .*: terminated 100.0 %; wrote .*implicit_uniform.vti\n5\n")
# With --mean, the time-weighted mean of a scalar along each path is one more array.
add_test(NAME cli.implicit_mean COMMAND bash -c "'$<TARGET_FILE:flowcave>' implicit --field rotation --field-dims 9 --mean vorticity_magnitude -q -o '${scratch}/implicit_mean.vti' && grep -c 'Name=\"mean_vorticity_magnitude\"' '${scratch}/implicit_mean.vti'")
set_tests_properties(cli.implicit_mean PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*implicit_mean.vti\n1\n")
add_test(NAME cli.implicit_bad_mean COMMAND ${fc} implicit --field rotation --field-dims 5 --mean density -o ${scratch}/implicit_bad_mean.vti)
set_tests_properties(cli.implicit_bad_mean PROPERTIES PASS_REGULAR_EXPRESSION "--mean: mean: \"density\" is not velocity_magnitude, vorticity_magnitude or normalized_helicity, and the built-in rotation field has no point arrays")
add_test(NAME cli.implicit_file_mean COMMAND bash -c "'$<TARGET_FILE:flowcave>' implicit --field '${PROJECT_SOURCE_DIR}/tests/data/field_ascii.vti' --mean pressure -q -o '${scratch}/implicit_file_mean.vti' && grep -a -c 'Name=\"mean_pressure\"' '${scratch}/implicit_file_mean.vti'")
set_tests_properties(cli.implicit_file_mean PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*implicit_file_mean.vti\n1\n")
add_test(NAME cli.implicit_missing_file_mean COMMAND ${fc} implicit --field ${PROJECT_SOURCE_DIR}/tests/data/field_ascii.vti --mean density -o ${scratch}/implicit_missing_mean.vti)
set_tests_properties(cli.implicit_missing_file_mean PROPERTIES PASS_REGULAR_EXPRESSION "--mean: .*field_ascii.vti:5: no point array named 'density' \\(found: pressure\\(1\\), velocity\\(3\\)\\)")
add_test(NAME cli.implicit_scene COMMAND ${fc} implicit --scene ${PROJECT_SOURCE_DIR}/config/scenes/tornado_implicit_box.json --field-dims 16 --dims 12 -q -o ${scratch}/implicit_scene.vti)
set_tests_properties(cli.implicit_scene PROPERTIES PASS_REGULAR_EXPRESSION "implicit flow of 1728 samples .*terminated [0-9.]+ %")
add_test(NAME cli.implicit_bad_face COMMAND ${fc} implicit --field uniform --field-dims 5 --inflow x-,w+ -o ${scratch}/implicit_bad.vti)
set_tests_properties(cli.implicit_bad_face PROPERTIES PASS_REGULAR_EXPRESSION "--inflow: 'w\\+' is not a face \\(x-, x\\+, y-, y\\+, z-, z\\+\\) or box")
add_test(NAME cli.implicit_painted COMMAND ${fc} implicit --scene ${PROJECT_SOURCE_DIR}/config/scenes/uniform_painted.json --field-dims 8 -q -o ${scratch}/implicit_painted.vti --write-inflow ${scratch}/implicit_inflow)
set_tests_properties(cli.implicit_painted PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*implicit_inflow/inflow_0.png \\(256x256, 3 strokes\\).*terminated 100.0 %")
add_test(NAME cli.implicit_surfaces COMMAND ${fc} implicit --scene ${PROJECT_SOURCE_DIR}/config/scenes/stream_surfaces.json --field-dims 24 -q -o ${scratch}/implicit_surfaces.vti --surfaces-out ${scratch}/implicit_surfaces.vtk)
set_tests_properties(cli.implicit_surfaces PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*implicit_surfaces.vtk: 4 surfaces, [1-9][0-9]+ triangles; the interval volume is 0.[0-9]+")
add_test(NAME cli.implicit_surfaces_need_an_interval COMMAND ${fc} implicit --field uniform --field-dims 5 -q -o ${scratch}/implicit_no.vti --surfaces-out ${scratch}/implicit_no.vtk)
set_tests_properties(cli.implicit_surfaces_need_an_interval PROPERTIES PASS_REGULAR_EXPRESSION "--surfaces-out: the scene has no .interval. to extract surfaces of")
# The stream tube drawn by the renderer (MBOIT), and a wall of it tile by tile as one frustum.
add_test(NAME cli.render_stream_surfaces COMMAND ${fc} render --scene ${PROJECT_SOURCE_DIR}/config/scenes/stream_surfaces.json --window no --cache none
         --width 160 --height 120 --out ${scratch}/cli_stream_surfaces)
set_tests_properties(cli.render_stream_surfaces PROPERTIES PASS_REGULAR_EXPRESSION "rendered [1-9][0-9]+ triangles, 1 frame at 160x120")
add_test(NAME cli.check_frustum_stream_surfaces COMMAND ${fc} check-frustum --scene ${PROJECT_SOURCE_DIR}/config/scenes/stream_surfaces.json
         --display ${PROJECT_SOURCE_DIR}/config/displays/wall3x2.json --tile-resolution 160x90 --cache none)
set_tests_properties(cli.check_frustum_stream_surfaces PROPERTIES PASS_REGULAR_EXPRESSION "\"passes\":true")
# The implicit flow volume ray-marched: the painted uniform flow, and its wall tile by tile.
add_test(NAME cli.render_painted_volume COMMAND ${fc} render --scene ${PROJECT_SOURCE_DIR}/config/scenes/uniform_painted.json --window no --cache none
         --width 96 --height 72 --out ${scratch}/cli_painted_volume)
set_tests_properties(cli.render_painted_volume PROPERTIES PASS_REGULAR_EXPRESSION "1 frame at 96x72 headless")
add_test(NAME cli.check_frustum_volume COMMAND ${fc} check-frustum --scene ${PROJECT_SOURCE_DIR}/config/scenes/uniform_painted.json
         --display ${PROJECT_SOURCE_DIR}/config/displays/wall3x2.json --tile-resolution 160x90 --cache none)
set_tests_properties(cli.check_frustum_volume PROPERTIES PASS_REGULAR_EXPRESSION "\"passes\":true")
# With transparent surfaces around it: the volume's samples in the MBOIT moments, and marched
# between the peeled layers with exact transparency; the dual texture and its animation.
add_test(NAME cli.check_frustum_volume_exact COMMAND ${fc} check-frustum --scene ${PROJECT_SOURCE_DIR}/config/scenes/stream_surfaces.json
         --display ${PROJECT_SOURCE_DIR}/config/displays/wall3x2.json --tile-resolution 160x90 --cache none --transparency exact)
set_tests_properties(cli.check_frustum_volume_exact PROPERTIES PASS_REGULAR_EXPRESSION "\"passes\":true")
add_test(NAME cli.check_frustum_dual_texture COMMAND ${fc} check-frustum --scene ${PROJECT_SOURCE_DIR}/config/scenes/dual_texture.json
         --display ${PROJECT_SOURCE_DIR}/config/displays/wall3x2.json --tile-resolution 160x90 --cache none --dims 24)
set_tests_properties(cli.check_frustum_dual_texture PROPERTIES PASS_REGULAR_EXPRESSION "\"passes\":true")
add_test(NAME cli.bench_implicit COMMAND ${fc} bench implicit --dims 12 --width 96 --height 54 --frames 1 --seeds 20 --max-steps 50)
set_tests_properties(cli.bench_implicit PROPERTIES PASS_REGULAR_EXPRESSION
  "\"bench\":\"implicit_advection\",.*\"dims\":12,.*\"samples\":1728,.*\"terminated\":[01].*\"bench\":\"implicit_render\",.*\"tubes\":true,\"volume\":false.*\"tubes\":false,\"volume\":true.*\"rmse_vs_exact\":[0-9.e-]+.*\"tubes\":true,\"volume\":true")
add_test(NAME cli.bench_ao COMMAND ${fc} bench ao --dims 16 --seeds 20 --max-steps 40 --voxels 16 --radius 3 --subdiv 1)
set_tests_properties(cli.bench_ao PROPERTIES PASS_REGULAR_EXPRESSION "\"bench\":\"line_ao\"")
# A row of the paper's tables carries the paper's time for it.
add_test(NAME cli.bench_ao_paper_row COMMAND ${fc} bench ao --dims 16 --seeds 20 --max-steps 40 --voxels 8 --radius 2 --subdiv 2)
set_tests_properties(cli.bench_ao_paper_row PROPERTIES PASS_REGULAR_EXPRESSION "\"paper_seconds\":0\\.14")

if(FLOWCAVE_CUDA)
  add_subdirectory(cuda)
endif()
add_test(NAME cli.stage_bench_quick COMMAND $<TARGET_FILE:flowcave_stage_bench> --quick --backend cpu)
set_tests_properties(cli.stage_bench_quick PROPERTIES PASS_REGULAR_EXPRESSION
  "\"bench\":\"trace\",\"backend\":\"cpu\".*\"bench\":\"extrude_dense_circle_to_ribbon\".*\"bench\":\"line_ao\".*\"bench\":\"distance_table_morph_stack\".*\"bench\":\"implicit_advection\"")

# Under the sanitizers (scripts/test.sh), the tests that open windows (GLX under Xvfb) or run
# MPI jobs check memory errors and undefined behaviour but not leaks: the window system's
# drivers and Open MPI's components are unloaded before exit, and what they leak cannot be
# told from ours (tests/sanitizers/lsan.supp holds the libraries that can). So do the
# full-resolution frustum checks: LeakSanitizer's own tracer thread has crashed (signal 11) at
# the exit of one, with llvmpipe's many threads; their code is leak-checked by the smaller ones.
if(FLOWCAVE_SANITIZE)
  get_property(all_tests DIRECTORY PROPERTY TESTS)
  foreach(t ${all_tests})
    if(t MATCHES "^mpi\\." OR t MATCHES "^cli\\.check_frustum_full_" OR t STREQUAL "cli.render_window" OR t STREQUAL "cli.run_cave_windows"
       OR t STREQUAL "cli.run_simulate_window")
      set_property(TEST ${t} APPEND PROPERTY ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::detect_leaks=0")
    endif()
  endforeach()
endif()

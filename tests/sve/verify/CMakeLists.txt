# Tests of sve/verify: metrics, image I/O, heat maps, counter rules and
# bisection in isolation; the sve-verify flow against fake_replay (a toy
# sve-replay); the CLI's exit status.
add_executable(sve_verify_fake_replay fake_replay.cpp)
target_link_libraries(sve_verify_fake_replay PRIVATE sve_verify)  # sve_image + nlohmann_json

emdavid_add_gtest(sve_verify_tests
  SOURCES test_metrics.cpp test_image_io.cpp test_counters.cpp test_bisect.cpp test_verify_flow.cpp
  LIBS sve_verify)
target_compile_definitions(sve_verify_tests PRIVATE FAKE_REPLAY_PATH="$<TARGET_FILE:sve_verify_fake_replay>")
add_dependencies(sve_verify_tests sve_verify_fake_replay)

# Exit status 1 (a frame beyond tolerance), not 2 (an error): the perturbed draw.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/scene.txt "frame\nrect 0 0 4 4 10 20 30 255\nrect 4 4 4 4 90 20 30 255\n")
add_test(NAME sve_verify_cli_exits_1_for_a_frame_beyond_tolerance
         COMMAND sh -c "\"$0\" \"$@\"; test $? -eq 1" $<TARGET_FILE:sve-verify> ${CMAKE_CURRENT_BINARY_DIR}/scene.txt
                 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_out --replay $<TARGET_FILE:sve_verify_fake_replay>
                 --tolerance exact --test-replay-arg=--perturb-draw --test-replay-arg=1)
add_test(NAME sve_verify_cli_exits_2_for_a_bad_tolerance
         COMMAND sh -c "\"$0\" \"$@\"; test $? -eq 2" $<TARGET_FILE:sve-verify> ${CMAKE_CURRENT_BINARY_DIR}/scene.txt
                 --tolerance psnr=abc)
set_tests_properties(sve_verify_cli_exits_1_for_a_frame_beyond_tolerance sve_verify_cli_exits_2_for_a_bad_tolerance
                     PROPERTIES LABELS unit)

# sve-sweep's smoke test: two settings on the toy trace through the fake
# replay (the real sweep is a separate command: docs/VERIFICATION.md).
add_test(NAME sve_sweep_quick_writes_json_table_and_plot
         COMMAND sh -c "rm -rf \"$2\" && \"$0\" --quick --trace toy=$1 --out \"$2\" --verify \"$3\" --replay \"$4\" && test -s \"$2/sweep.json\" && test -s \"$2/sweep.md\" && test -s \"$2/sweep.png\""
                 ${PROJECT_SOURCE_DIR}/sve/verify/tools/sve-sweep ${CMAKE_CURRENT_BINARY_DIR}/scene.txt
                 ${CMAKE_CURRENT_BINARY_DIR}/sweep_out $<TARGET_FILE:sve-verify> $<TARGET_FILE:sve_verify_fake_replay>)
set_tests_properties(sve_sweep_quick_writes_json_table_and_plot PROPERTIES LABELS unit)

# The one SVE command on small frames: trace, simDavid replay with geometry
# and memory traces, verification, cachesim, index (tools/sve-demo.sh).
# Every program it runs is part of `all`. Under ASan the traced program
# carries Mesa (not instrumented): its process-lifetime allocations are not
# ours to report, as in tests/conformance.
if(TARGET sve-replay AND TARGET sve_tracer_gles AND TARGET sve-dump AND TARGET cachesim_cli)
  add_test(NAME sve_demo_small_frames_writes_every_artefact_and_verifies
           COMMAND sh -c "rm -rf \"$1\" && bash \"$0\" \"$1\" --build \"$2\" --size 64x64 --frames 2 --no-build && test -s \"$1/index.md\" && test -s \"$1/lit_mesh/simdavid/memory.texture.din\" -o -s \"$1/textured/simdavid/memory.texture.din\""
                   ${PROJECT_SOURCE_DIR}/tools/sve-demo.sh ${CMAKE_CURRENT_BINARY_DIR}/demo_out ${CMAKE_BINARY_DIR})
  set_tests_properties(sve_demo_small_frames_writes_every_artefact_and_verifies PROPERTIES
                       LABELS integration ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0" TIMEOUT 300)
  add_test(NAME sve_verify_bisects_to_a_draw_skipped_on_a_real_trace
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bisect_real_trace.sh ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/bisect_out)
  set_tests_properties(sve_verify_bisects_to_a_draw_skipped_on_a_real_trace PROPERTIES
                       LABELS integration ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0" TIMEOUT 120)
endif()

# A negative --heatmap-scale is refused, not read as "each frame's max".
add_test(NAME sve_verify_refuses_a_negative_heatmap_scale
         COMMAND sh -c "! \"$0\" --heatmap-scale -2 \"$0\" out 2> err.txt && grep -q \"heatmap-scale: Value -2 not in range 0 to 65535\" err.txt" $<TARGET_FILE:sve-verify>)
set_tests_properties(sve_verify_refuses_a_negative_heatmap_scale PROPERTIES LABELS unit)

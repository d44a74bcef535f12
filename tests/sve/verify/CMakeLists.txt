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

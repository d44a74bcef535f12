# Tests of sve/replay: the replay loop on traces written here with the
# sve_trace writer (test_replay; its CLI case runs sve-replay), and the round
# trip of a real program traced on Mesa (test_round_trip).
emdavid_add_gtest(sve_replay_tests SOURCES test_replay.cpp trace_builder.cpp LIBS sve_replay sve_trace sve_image
                  LABELS sve)
add_dependencies(sve_replay_tests sve-replay)
target_compile_definitions(sve_replay_tests PRIVATE SVE_REPLAY="$<TARGET_FILE:sve-replay>")

# The round trip runs sve-scenes (and tests/sve/tracer's tracer_probe)
# under the tracer shim on Mesa, then
# sve-replay on each target, as subprocesses; the tolerance classes are the
# conformance suite's own source file.
find_library(SVE_ROUND_TRIP_MESA_GLES NAMES GLESv1_CM REQUIRED NO_CMAKE_PATH NO_CMAKE_ENVIRONMENT_PATH)
find_library(SVE_ROUND_TRIP_MESA_EGL NAMES EGL REQUIRED NO_CMAKE_PATH NO_CMAKE_ENVIRONMENT_PATH)
get_filename_component(_mesa_dir ${SVE_ROUND_TRIP_MESA_GLES} DIRECTORY)
emdavid_add_gtest(sve_round_trip_tests
  SOURCES test_round_trip.cpp ${PROJECT_SOURCE_DIR}/tests/conformance/tolerances.cpp
  LIBS sve_verify
  LABELS sve)
add_dependencies(sve_round_trip_tests sve-scenes tracer_probe sve-replay sve_tracer_gles sve_tracer_egl)
target_compile_definitions(sve_round_trip_tests PRIVATE
  SVE_SCENES="$<TARGET_FILE:sve-scenes>"
  SVE_TRACER_PROBE="$<TARGET_FILE:tracer_probe>"
  SVE_REPLAY="$<TARGET_FILE:sve-replay>"
  SVE_SHIM_DIR="$<TARGET_FILE_DIR:sve_tracer_gles>"
  SVE_MESA_GLES="${_mesa_dir}/libGLESv1_CM.so.1"
  SVE_MESA_EGL="${_mesa_dir}/libEGL.so.1"
  SVE_ROUND_TRIP_SANITIZE=$<BOOL:${EMDAVID_SANITIZE}>)

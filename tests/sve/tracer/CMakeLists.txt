# Tests of the tracer shim (sve/tracer). tracer_probe is a plain GLES 1.1
# program linked against the system SONAMEs by full path (as
# tests/conformance does); the tests run it under the shim with Mesa and
# with our libraries behind it and read the trace back with sve_trace.
find_package(Threads REQUIRED)
add_executable(tracer_probe tracer_probe.cpp)
target_link_libraries(tracer_probe PRIVATE ${SVE_SYSTEM_GLES} ${SVE_SYSTEM_EGL} Threads::Threads)

emdavid_add_gtest(sve_tracer_tests
  SOURCES test_real_library.cpp test_client_state.cpp test_shim_trace.cpp
  LIBS sve_tracer_core sve_trace
  LABELS sve)
add_dependencies(sve_tracer_tests tracer_probe sve_tracer_gles sve_tracer_egl emdavid_libgles emdavid_libegl)
target_compile_definitions(sve_tracer_tests PRIVATE
  SVE_TRACER_PROBE="$<TARGET_FILE:tracer_probe>"
  SVE_TRACER_SHIM_DIR="$<TARGET_FILE_DIR:sve_tracer_gles>"
  SVE_TRACER_OURS_DIR="$<TARGET_FILE_DIR:emdavid_libgles>"
  SVE_TRACER_MESA_GLES="${SVE_SYSTEM_LIBDIR}/libGLESv1_CM.so.1"
  SVE_TRACER_MESA_EGL="${SVE_SYSTEM_LIBDIR}/libEGL.so.1"
  SVE_TRACER_SANITIZE=$<BOOL:${EMDAVID_SANITIZE}>)

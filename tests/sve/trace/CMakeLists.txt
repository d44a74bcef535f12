# sve_trace: the format (round trip of every argument kind, seeded
# corruption), the call table against entry_points.list, invoke() and the
# dispatch loaders against our shared libraries and Mesa's.
emdavid_add_gtest(sve_trace_tests
  SOURCES test_trace_round_trip.cpp test_trace_corruption.cpp test_call_table.cpp test_call_text.cpp
          test_dispatch_load.cpp test_trace_corpus.cpp trace_samples.cpp
  LIBS sve_trace ${CMAKE_DL_LIBS})
target_compile_definitions(sve_trace_tests PRIVATE
  SVE_ENTRY_POINTS_LIST="${PROJECT_SOURCE_DIR}/gles_api/entry_points.list"
  SVE_TRACE_CORPUS="${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/trace_reader"
  SVE_OUR_GLES="$<TARGET_FILE:emdavid_libgles>"
  SVE_OUR_EGL="$<TARGET_FILE:emdavid_libegl>"
  SVE_MESA_GLES="/usr/lib/x86_64-linux-gnu/libGLESv1_CM.so.1"
  SVE_MESA_EGL="/usr/lib/x86_64-linux-gnu/libEGL.so.1")
# The loader test opens build/lib's libraries: build them first.
add_dependencies(sve_trace_tests emdavid_libgles emdavid_libegl)

# sve-dump's --calls takes call indices only: "-1" is refused by name (stoull
# alone would read it as 2^64-1 and print an empty range without a word).
if(TARGET sve-dump)
  add_test(NAME sve_dump_refuses_a_negative_call_index
           COMMAND sh -c "! \"$0\" /nonexistent.svet --calls -1:5 2> err.txt && grep -q \"'-1:5' is not A:B\" err.txt"
                   $<TARGET_FILE:sve-dump>)
  set_tests_properties(sve_dump_refuses_a_negative_call_index PROPERTIES LABELS unit)
endif()

# cachesim tests: hand-checked policy traces, trace formats, both command
# lines, routing and reports, and equality with the benchmark's peer.
emdavid_add_gtest(cachesim_tests
  SOURCES test_policies.cpp test_traces.cpp test_options.cpp test_system.cpp test_peer.cpp
          ${PROJECT_SOURCE_DIR}/bench/cachesim_peer.cpp ${PROJECT_SOURCE_DIR}/bench/cachesim_workload.cpp
  LIBS cachesim cachesim_tool
  LABELS cachesim)
target_include_directories(cachesim_tests PRIVATE ${PROJECT_SOURCE_DIR}/bench)

# The CLI's error path: a malformed din line names the file, line and text
# and the exit status is non-zero.
add_test(NAME cachesim_cli_malformed_din_names_the_line
         COMMAND ${CMAKE_COMMAND} -E env sh -c
                 "printf '0 10\\n0 1g\\n' > bad.din; ! $<TARGET_FILE:cachesim_cli> run --cache c:size=1k bad.din 2> err.txt && grep -q \"bad.din:2: address '1g' is not hexadecimal: '0 1g'\" err.txt")
set_tests_properties(cachesim_cli_malformed_din_names_the_line PROPERTIES LABELS "unit;cachesim")

# The trace readers on arbitrary bytes (replayed from the corpus in every
# build; a campaign with tools/fuzz.sh's EMDAVID_FUZZ=ON clang build).
emdavid_add_fuzz_target(cachesim_trace_reader SOURCE trace_reader_fuzz.cpp
                        CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_corpus LIBS cachesim)

# The benchmarks' shared command-line and statistics helpers (bench/*.h).
emdavid_add_gtest(bench_helper_tests SOURCES test_bench_helpers.cpp LABELS bench)
target_include_directories(bench_helper_tests PRIVATE ${PROJECT_SOURCE_DIR}/bench)

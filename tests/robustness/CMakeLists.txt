# Robustness: stiff numerics, bad input and a seeded random-call stream
# through the whole stack in one process (GL -> T&L -> driver -> checking
# link -> in-process board -> model). The tests reach into gles_api/src to
# build a context over a device whose link they check (stack.h), and link
# the GL libraries whole so the weak entry-point references of
# entry_points.h see every function that exists.
emdavid_add_gtest(robustness_tests
  SOURCES test_numeric.cpp
  LIBS -Wl,--whole-archive emdavid_gl emdavid_gles -Wl,--no-whole-archive links emdavid_model)
target_include_directories(robustness_tests PRIVATE ${PROJECT_SOURCE_DIR}/gles_api/src)

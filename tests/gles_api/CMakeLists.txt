# gles_api tests. The unit tests reach into gles_api/src (the context and the
# T&L pools) to look at state and at the triangles T&L hands the driver.
emdavid_add_gtest(gles_api_tests
  SOURCES test_matrix.cpp test_lighting.cpp test_clip.cpp test_state.cpp
  LIBS emdavid_gl)
target_include_directories(gles_api_tests PRIVATE ${PROJECT_SOURCE_DIR}/gles_api/src)

emdavid_add_gtest(gles_api_egl_tests
  SOURCES test_egl_e2e.cpp
  LIBS emdavid_gles
  LABELS integration)

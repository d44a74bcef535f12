# gles_api tests. The unit tests reach into gles_api/src (the context and the
# T&L pools) to look at state and at the triangles T&L hands the driver.
emdavid_add_gtest(gles_api_tests
  SOURCES test_matrix.cpp test_lighting.cpp test_clip.cpp test_state.cpp
  LIBS emdavid_gl)
target_include_directories(gles_api_tests PRIVATE ${PROJECT_SOURCE_DIR}/gles_api/src)

# Queries (every row in every type), errors with state unchanged, fixed forms.
emdavid_add_gtest(gles_api_state_tests
  SOURCES test_get.cpp test_errors.cpp test_fixed.cpp
  LIBS emdavid_gl)
target_include_directories(gles_api_state_tests PRIVATE ${PROJECT_SOURCE_DIR}/gles_api/src)

# Fragment state through the whole stack, read back from the device.
emdavid_add_gtest(gles_api_state_render_tests
  SOURCES test_state_render.cpp
  LIBS emdavid_gles
  LABELS integration)

# Primitives, arrays, buffers, clip planes (geom): the triangles T&L sends,
# checked against a reference evaluation and against pixels Mesa rendered.
emdavid_add_gtest(gles_api_geom_tests
  SOURCES test_points_lines.cpp test_lines.cpp test_draw.cpp
  LIBS emdavid_gl)
target_include_directories(gles_api_geom_tests PRIVATE ${PROJECT_SOURCE_DIR}/gles_api/src)

# The same primitives through the driver and the rasterizer model, read back.
emdavid_add_gtest(gles_api_geom_render_tests
  SOURCES test_geom_render.cpp
  LIBS emdavid_gl links
  LABELS integration)
target_include_directories(gles_api_geom_render_tests PRIVATE ${PROJECT_SOURCE_DIR}/gles_api/src)

emdavid_add_gtest(gles_api_egl_tests
  SOURCES test_egl_e2e.cpp test_egl_api.cpp
  LIBS emdavid_gles
  LABELS integration)

# Textures, compressed formats, pixels and framebuffer objects on the real
# driver and emulated board (stored texels read back through the link).
emdavid_add_gtest(gles_api_tex_tests
  SOURCES test_tex_image.cpp test_tex_compressed.cpp test_tex_pixels.cpp test_tex_env.cpp test_tex_cube.cpp
          test_fbo.cpp
  LIBS emdavid_gl links)
target_include_directories(gles_api_tex_tests PRIVATE ${PROJECT_SOURCE_DIR}/gles_api/src)

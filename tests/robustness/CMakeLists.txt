# Robustness: stiff numerics, bad input and a seeded random-call stream
# through the whole stack in one process (GL -> T&L -> driver -> checking
# link -> in-process board -> model). The tests reach into gles_api/src to
# build a context over a device whose link they check (stack.h), and link
# the GL libraries whole so the weak entry-point references of
# entry_points.h see every function that exists.
find_path(ROBUST_GLES_INCLUDE GLES/gl.h REQUIRED)
set(_enums ${CMAKE_CURRENT_BINARY_DIR}/generated/gl_enums.h)
add_custom_command(
  OUTPUT ${_enums}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gen_gl_enums.py ${_enums}
          ${ROBUST_GLES_INCLUDE}/GLES/gl.h ${ROBUST_GLES_INCLUDE}/GLES/glext.h
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gen_gl_enums.py ${ROBUST_GLES_INCLUDE}/GLES/gl.h
          ${ROBUST_GLES_INCLUDE}/GLES/glext.h
  COMMENT "robustness: GL enum table from the Khronos headers"
  VERBATIM)

emdavid_add_gtest(robustness_tests
  SOURCES test_numeric.cpp test_bad_input.cpp test_random_calls.cpp ${_enums}
  LIBS -Wl,--whole-archive emdavid_gl emdavid_gles -Wl,--no-whole-archive links emdavid_model)
target_include_directories(robustness_tests PRIVATE ${PROJECT_SOURCE_DIR}/gles_api/src
                                                    ${CMAKE_CURRENT_BINARY_DIR}/generated)

# Model tests. a1's rasterizer/command-processor tests and a2's texture,
# combiner, cache and timing tests build as two binaries so each stays fast.
file(GLOB EMDAVID_MODEL_UNIT_TESTS CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/test_texture*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/test_combiner*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/test_cache*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/test_timing*.cpp)
if(EMDAVID_MODEL_UNIT_TESTS)
  emdavid_add_gtest(emdavid_model_unit_tests SOURCES ${EMDAVID_MODEL_UNIT_TESTS} LIBS emdavid_model)
  target_include_directories(emdavid_model_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/emdavid_model/src)
endif()

emdavid_add_gtest(emdavid_model_tests
  SOURCES test_registers.cpp test_vb.cpp test_raster.cpp test_fragment_ops.cpp test_spans.cpp
  LIBS emdavid_model)
target_include_directories(emdavid_model_tests PRIVATE ${PROJECT_SOURCE_DIR}/emdavid_model/src)

# Scratch timing (not a test; see docs/rasterizer.md "Performance").
add_executable(emdavid_span_timing span_timing.cpp)
target_link_libraries(emdavid_span_timing PRIVATE emdavid_model)

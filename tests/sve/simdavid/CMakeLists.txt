# simDavid tests: test_back*.cpp (simback: the back half in isolation, on
# simdavid_back) and test_front*.cpp (simfront: the GL front on simdavid).
emdavid_add_gtest(simdavid_back_tests
  SOURCES test_back_raster.cpp test_back_texture.cpp test_back_fragment.cpp test_back_memory.cpp
  LIBS simdavid_back)
target_include_directories(simdavid_back_tests PRIVATE ${PROJECT_SOURCE_DIR}/sve/simdavid/src)

file(GLOB _simdavid_front_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_front*.cpp)
if(_simdavid_front_tests AND TARGET simdavid)
  emdavid_add_gtest(simdavid_front_tests SOURCES ${_simdavid_front_tests} LIBS simdavid)
endif()

# simDavid tests: test_back*.cpp (simback: the back half in isolation, on
# simdavid_back) and test_front*.cpp (simfront: the GL front on simdavid).
emdavid_add_gtest(simdavid_back_tests
  SOURCES test_back_raster.cpp test_back_texture.cpp test_back_fragment.cpp test_back_memory.cpp test_back_etc1.cpp
  LIBS simdavid_back)
target_include_directories(simdavid_back_tests PRIVATE ${PROJECT_SOURCE_DIR}/sve/simdavid/src)

file(GLOB _simdavid_front_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_front*.cpp)
list(FILTER _simdavid_front_tests EXCLUDE REGEX "test_front_scenes")
if(_simdavid_front_tests AND TARGET simdavid)
  emdavid_add_gtest(simdavid_front_tests SOURCES ${_simdavid_front_tests} LIBS simdavid)
  # The stage tests reach the front's internals (context.h, front.h).
  target_include_directories(simdavid_front_tests PRIVATE ${PROJECT_SOURCE_DIR}/sve/simdavid/src)
endif()

# The demo scenes on simDavid and on Mesa in one process: apps/' emdavid_scenes
# (which links no GL) with its gl* calls going through
# test_front_scenes_gl.cpp's forwarders (no GL library is linked; Mesa is
# dlopened).
if(TARGET simdavid AND TARGET sve_verify AND TARGET emdavid_scenes)
  emdavid_add_gtest(simdavid_front_scene_tests
    SOURCES test_front_scenes.cpp test_front_scenes_gl.cpp
    LIBS emdavid_scenes simdavid sve_verify ${CMAKE_DL_LIBS}
    LABELS mesa)
endif()

# simDavid, the float functional reference (README.md, docs/SIMDAVID.md).
# simdavid_back: rasterizer, texturing, per-fragment operations, graphics
# memory (raster.h); needs nothing of GL but the Khronos enum values.
# simdavid: the GL front (API state machine, T&L, clipping, assembly) on top,
# exposing simdavid::Device and its sve::GlesDispatch.
add_library(simdavid_back STATIC
  src/counts.cpp
  src/etc1.cpp
  src/fragment.cpp
  src/graphics_memory.cpp
  src/raster.cpp
  src/texenv.cpp
  src/texture.cpp)
target_include_directories(simdavid_back PUBLIC include PRIVATE src)
# The reference must stay fast enough to replay scenes (<= 50 ms a frame).
target_compile_options(simdavid_back PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)

file(GLOB _simdavid_front_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/api_*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/device.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/context.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/fetch.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/tnl.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/clip.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/assembly.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/geometry_trace.cpp)
if(_simdavid_front_sources AND TARGET sve_trace)
  find_package(nlohmann_json 3 REQUIRED)  # Device::dump_state
  add_library(simdavid STATIC ${_simdavid_front_sources})
  target_include_directories(simdavid PUBLIC include PRIVATE src)
  target_link_libraries(simdavid PUBLIC simdavid_back sve_trace PRIVATE nlohmann_json::nlohmann_json)
  target_compile_options(simdavid PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)
endif()

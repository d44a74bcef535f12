# gles_api: OpenGL ES 1.1 common profile (state, matrix stacks, T&L, clipping,
# texture upload) and EGL 1.4 over ddi::Device. Firmware style: no exceptions,
# no RTTI, fixed pools allocated at context creation. May include ddi, hw_regs,
# links (EGL opens the back end) and the Khronos headers; nothing above it.
#
#   emdavid_gl    the GL entry points (future libGLESv1_CM)
#   emdavid_gles  emdavid_gl + EGL (future libEGL); what applications link
add_library(emdavid_gl STATIC
  src/context.cpp
  src/draw.cpp
  src/get.cpp
  src/lighting_api.cpp
  src/matrix.cpp
  src/state.cpp
  src/texture.cpp
  src/tnl.cpp
  src/validate.cpp)
target_include_directories(emdavid_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(emdavid_gl PUBLIC ddi hw_regs)
emdavid_firmware(emdavid_gl)

add_library(emdavid_gles STATIC egl/egl.cpp)
target_link_libraries(emdavid_gles PUBLIC emdavid_gl links)
emdavid_firmware(emdavid_gles)

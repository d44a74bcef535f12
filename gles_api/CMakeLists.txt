# gles_api: OpenGL ES 1.1 common profile (state, matrix stacks, T&L, clipping,
# texture upload) and EGL 1.4 over ddi::Device. Firmware style: no exceptions,
# no RTTI, fixed pools allocated at context creation. May include ddi, hw_regs,
# links (EGL opens the back end) and the Khronos headers; nothing above it.
#
#   emdavid_gl      the GL entry points (static)
#   emdavid_gles    emdavid_gl + EGL (static): the embedded target's library,
#                   and what the in-tree programs and tests link
#   emdavid_libgles libGLESv1_CM.so.1 in <build>/lib: GL, the EGL
#                   implementation, driver and link; exports the gl* names
#   emdavid_libegl  libEGL.so.1 in <build>/lib: the egl* names, each
#                   forwarding to the implementation in libGLESv1_CM.so.1
#
# entry_points.list is the one list of exported names; gen_entry_points.py
# turns it into both version scripts, eglGetProcAddress's table and the
# forwarders (docs/gles_api.md, "ABI").
find_path(EMDAVID_KHRONOS_INCLUDE_DIR EGL/egl.h REQUIRED DOC "Khronos EGL/GLES headers (libegl-dev, libgles-dev)")
set(EMDAVID_ENTRY_POINT_HEADERS
  ${EMDAVID_KHRONOS_INCLUDE_DIR}/GLES/gl.h
  ${EMDAVID_KHRONOS_INCLUDE_DIR}/GLES/glext.h
  ${EMDAVID_KHRONOS_INCLUDE_DIR}/EGL/egl.h
  ${EMDAVID_KHRONOS_INCLUDE_DIR}/EGL/eglext.h
  ${CMAKE_CURRENT_SOURCE_DIR}/include/EGL/eglext_emdavid.h)
set(gen ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(gen_files ${gen}/proc_table.inc ${gen}/GLESv1_CM.map ${gen}/EGL.map ${gen}/egl_impl.h
              ${gen}/egl_impl_table.cpp ${gen}/egl_forward.cpp)
add_custom_command(
  OUTPUT ${gen_files}
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/gen_entry_points.py
          --list ${CMAKE_CURRENT_SOURCE_DIR}/entry_points.list --out ${gen} ${EMDAVID_ENTRY_POINT_HEADERS}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gen_entry_points.py ${CMAKE_CURRENT_SOURCE_DIR}/entry_points.list
          ${EMDAVID_ENTRY_POINT_HEADERS}
  COMMENT "gles_api: entry points from entry_points.list"
  VERBATIM)

add_library(emdavid_gl STATIC
  src/buffers.cpp
  src/clip_planes.cpp
  src/compressed.cpp
  src/context.cpp
  src/draw.cpp
  src/draw_tex.cpp
  src/enable.cpp
  src/extensions.cpp
  src/fbo.cpp
  src/fixed.cpp
  src/get.cpp
  src/lighting_api.cpp
  src/lines.cpp
  src/matrix.cpp
  src/palette.cpp
  src/pixels.cpp
  src/points.cpp
  src/query_table.cpp
  src/state.cpp
  src/texenv.cpp
  src/texgen.cpp
  src/texture.cpp
  src/tnl.cpp
  src/validate.cpp)
target_include_directories(emdavid_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The OES and EGL extension prototypes are part of what we implement.
target_compile_definitions(emdavid_gl PUBLIC GL_GLEXT_PROTOTYPES EGL_EGLEXT_PROTOTYPES)
target_link_libraries(emdavid_gl PUBLIC ddi hw_regs)
emdavid_firmware(emdavid_gl)

add_library(emdavid_gles STATIC egl/egl.cpp ${gen}/proc_table.inc)
target_include_directories(emdavid_gles PRIVATE ${gen})
target_link_libraries(emdavid_gles PUBLIC emdavid_gl links)
emdavid_firmware(emdavid_gles)

# The shared libraries. -Bsymbolic binds every reference inside a library to
# its own definition, so a process that also loaded another libGL (whose gl*
# would otherwise interpose) still runs ours wherever our code calls or takes
# the address of a GL function (eglGetProcAddress, eglWaitClient).
set(EMDAVID_LIB_DIR ${PROJECT_BINARY_DIR}/lib)
function(emdavid_khronos_library target output version map)
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME ${output} VERSION ${version} SOVERSION 1
    LIBRARY_OUTPUT_DIRECTORY ${EMDAVID_LIB_DIR}
    LINK_DEPENDS ${map})
  target_link_options(${target} PRIVATE -Wl,--version-script=${map} -Wl,-Bsymbolic -Wl,--no-undefined-version)
  if(NOT EMDAVID_SANITIZE)  # the sanitizer runtimes resolve from the executable
    target_link_options(${target} PRIVATE -Wl,-z,defs)
  endif()
  if(EMDAVID_SIZE_OPT)  # what each component contributes, for tools/footprint.sh
    target_link_options(${target} PRIVATE -Wl,-Map=${EMDAVID_LIB_DIR}/${output}.map)
  endif()
  emdavid_firmware(${target})
endfunction()

add_library(emdavid_libgles SHARED ${gen}/egl_impl_table.cpp)
target_include_directories(emdavid_libgles PRIVATE ${gen})
target_link_libraries(emdavid_libgles PRIVATE emdavid_gles)
emdavid_khronos_library(emdavid_libgles GLESv1_CM 1.1.0 ${gen}/GLESv1_CM.map)

add_library(emdavid_libegl SHARED ${gen}/egl_forward.cpp)
target_include_directories(emdavid_libegl PRIVATE ${gen} ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(emdavid_libegl PRIVATE EGL_EGLEXT_PROTOTYPES)
target_link_libraries(emdavid_libegl PRIVATE emdavid_libgles)
# $ORIGIN first: libEGL always pairs with the libGLESv1_CM beside it (another
# vendor's libGLESv1_CM lacks the private table).
set_target_properties(emdavid_libegl PROPERTIES BUILD_RPATH "\$ORIGIN" INSTALL_RPATH "\$ORIGIN")
emdavid_khronos_library(emdavid_libegl EGL 1.4.0 ${gen}/EGL.map)

# Install: the shared libraries with their links, the static variant (the
# embedded target links emdavid_gles and what it needs), our EGL extension
# header (the Khronos headers are the system's), and pkg-config files that
# locate the prefix from their own directory, so any --prefix works.
install(TARGETS emdavid_libgles emdavid_libegl LIBRARY DESTINATION lib)
install(TARGETS emdavid_gles emdavid_gl ddi links host_emu emdavid_model ARCHIVE DESTINATION lib/emdavid)
install(FILES include/EGL/eglext_emdavid.h DESTINATION include/EGL)
install(FILES pkgconfig/glesv1_cm.pc pkgconfig/egl.pc DESTINATION lib/pkgconfig)

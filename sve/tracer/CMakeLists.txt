# sve/tracer: the tracer shim (README.md). libGLESv1_CM.so.1 + libEGL.so.1 in
# <build>/sve/lib with the standard SONAMEs and exports, so an unmodified
# program runs under it with LD_LIBRARY_PATH=<build>/sve/lib; each call is
# recorded through sve_trace's writer and forwarded to the real library
# (dlopened: Mesa, ours, or SVE_REAL_GLES / SVE_REAL_EGL). Host code, full
# C++20. May include sve_trace and the Khronos headers; nothing of the stack.
set(gen ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(entry_list ${PROJECT_SOURCE_DIR}/gles_api/entry_points.list)
add_custom_command(
  OUTPUT ${gen}/GLESv1_CM.map ${gen}/EGL.map
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/gen_export_maps.py --list ${entry_list}
          --gles-map ${gen}/GLESv1_CM.map --egl-map ${gen}/EGL.map
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gen_export_maps.py ${entry_list} ${PROJECT_SOURCE_DIR}/gles_api/gen_entry_points.py
  COMMENT "sve/tracer: export maps from entry_points.list"
  VERBATIM)
add_custom_target(sve_tracer_maps DEPENDS ${gen}/GLESv1_CM.map ${gen}/EGL.map)

# Without SVE_REAL_* or a later LD_LIBRARY_PATH entry the shim forwards to
# the system's library (Debian: Mesa), found where the linker finds it.
# (SVE_SYSTEM_GLES / SVE_SYSTEM_EGL also link the test and bench programs.)
find_library(SVE_SYSTEM_GLES NAMES GLESv1_CM REQUIRED NO_CMAKE_PATH NO_CMAKE_ENVIRONMENT_PATH)
find_library(SVE_SYSTEM_EGL NAMES EGL REQUIRED NO_CMAKE_PATH NO_CMAKE_ENVIRONMENT_PATH)
get_filename_component(_libdir ${SVE_SYSTEM_GLES} DIRECTORY)
set(SVE_SYSTEM_LIBDIR ${_libdir} CACHE INTERNAL "directory of the system's libGLESv1_CM.so.1 / libEGL.so.1")

# The session and its state tracking, separately testable.
add_library(sve_tracer_core STATIC src/client_state.cpp src/real_library.cpp)
target_include_directories(sve_tracer_core PUBLIC src)
target_link_libraries(sve_tracer_core PUBLIC sve_trace)

set(SVE_LIB_DIR ${PROJECT_BINARY_DIR}/sve/lib)
function(sve_tracer_library target output map)
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME ${output} VERSION 1.0.0 SOVERSION 1
    LIBRARY_OUTPUT_DIRECTORY ${SVE_LIB_DIR}
    LINK_DEPENDS ${map})
  add_dependencies(${target} sve_tracer_maps)
  # -Bsymbolic: the wrappers eglGetProcAddress hands out are the shim's own.
  target_link_options(${target} PRIVATE -Wl,--version-script=${map} -Wl,-Bsymbolic -Wl,--no-undefined-version)
  if(NOT EMDAVID_SANITIZE)  # the sanitizer runtimes resolve from the executable
    target_link_options(${target} PRIVATE -Wl,-z,defs)
  endif()
endfunction()

add_library(sve_tracer_gles SHARED src/session.cpp src/entry_points.cpp)
target_compile_definitions(sve_tracer_gles PRIVATE SVE_SYSTEM_LIBDIR="${SVE_SYSTEM_LIBDIR}")
target_link_libraries(sve_tracer_gles PRIVATE sve_tracer_core ${CMAKE_DL_LIBS})
sve_tracer_library(sve_tracer_gles GLESv1_CM ${gen}/GLESv1_CM.map)

add_library(sve_tracer_egl SHARED src/egl_forward.cpp)
target_link_libraries(sve_tracer_egl PRIVATE sve_tracer_gles sve_trace)
# $ORIGIN: the shim's libEGL always pairs with the shim's libGLESv1_CM.
set_target_properties(sve_tracer_egl PROPERTIES BUILD_RPATH "\$ORIGIN")
sve_tracer_library(sve_tracer_egl EGL ${gen}/EGL.map)

# The shim's cost to a program (README.md, "Overhead"): a plain GLES 1.1
# program like any other, run with and without the shim.
if(EMDAVID_BENCH)
  add_executable(sve-tracer-overhead bench/tracer_overhead.cpp)
  target_link_libraries(sve-tracer-overhead PRIVATE ${SVE_SYSTEM_GLES} ${SVE_SYSTEM_EGL})
  add_dependencies(sve-tracer-overhead sve_tracer_gles sve_tracer_egl)
endif()

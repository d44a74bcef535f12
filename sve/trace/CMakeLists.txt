# sve_trace: the trace format and the one GLES/EGL call table of the SVE
# (README.md). Host library, full C++20. May include the Khronos headers and
# gles_api's EGL/eglext_emdavid.h (a plain C header); nothing of the stack.
#
#   sve_trace  call table, GlesDispatch/EglDispatch + loaders, invoke(),
#              pointer extents, TraceWriter/TraceReader, text form
#   sve-dump   the trace as text (docs/TRACE.md)
#   sve-trace-bench  writer/reader throughput, JSON (EMDAVID_BENCH)
set(gen ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(gen_files ${gen}/sve/call_id.h ${gen}/sve/dispatch_table.h ${gen}/sve/call_list.inc
              ${gen}/call_table.cpp ${gen}/dispatch.cpp ${gen}/invoke.cpp ${gen}/pointer_extent.cpp
              ${gen}/enum_names.cpp)
set(gl_headers ${EMDAVID_KHRONOS_INCLUDE_DIR}/GLES/gl.h ${EMDAVID_KHRONOS_INCLUDE_DIR}/GLES/glext.h)
set(egl_headers ${EMDAVID_KHRONOS_INCLUDE_DIR}/EGL/egl.h ${EMDAVID_KHRONOS_INCLUDE_DIR}/EGL/eglext.h
                ${PROJECT_SOURCE_DIR}/gles_api/include/EGL/eglext_emdavid.h)
set(entry_list ${PROJECT_SOURCE_DIR}/gles_api/entry_points.list)
add_custom_command(
  OUTPUT ${gen_files}
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/gen_calls.py --list ${entry_list} --out ${gen}
          --gl-headers ${gl_headers} --egl-headers ${egl_headers}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gen_calls.py ${entry_list} ${PROJECT_SOURCE_DIR}/gles_api/gen_entry_points.py
          ${gl_headers} ${egl_headers}
  COMMENT "sve/trace: call table from entry_points.list"
  VERBATIM)

add_library(sve_trace STATIC
  src/call.cpp
  src/call_text.cpp
  src/invoke_support.cpp
  src/pointer_extent_support.cpp
  src/record_codec.cpp
  src/trace_reader.cpp
  src/trace_writer.cpp
  ${gen_files})
target_include_directories(sve_trace
  PUBLIC include ${gen} ${PROJECT_SOURCE_DIR}/gles_api/include
  PRIVATE src)
target_link_libraries(sve_trace PRIVATE emdavid_wire)  # wire::crc32, the stack's one CRC-32
# The dispatch tables name the OES and EGL extension prototypes.
target_compile_definitions(sve_trace PUBLIC GL_GLEXT_PROTOTYPES=1 EGL_EGLEXT_PROTOTYPES=1)

add_executable(sve-dump tools/sve_dump.cpp)
target_link_libraries(sve-dump PRIVATE sve_trace)

if(EMDAVID_BENCH)
  add_executable(sve-trace-bench tools/sve_trace_bench.cpp)
  target_link_libraries(sve-trace-bench PRIVATE sve_trace)
endif()

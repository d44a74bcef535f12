# Tests of sve/, one subfolder per part (trace, tracer, simdavid, replay, verify).
foreach(part trace tracer simdavid replay verify)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

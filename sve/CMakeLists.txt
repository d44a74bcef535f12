# sve: the simulation and verification environment (README.md). Each part is
# its own folder; a part appears in the build once it has a CMakeLists.txt.
foreach(part trace tracer simdavid replay verify)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

# tests/cross: the demo apps of a cross build (armel, aarch64) run under
# qemu-user and must write the same PNG frames, bit for bit, as the native
# build's apps (compare_frames.py); libm_probe's results of the libm
# functions the stack calls must be the same too, but for the differences
# measured and listed here (compare_output.cmake).
# The tests are registered in the cross tree (tools/cross-build.sh configures
# it with EMDAVID_CROSS_REFERENCE = the native build tree); the native tree
# builds only the reference probe.
add_executable(cross_libm_probe libm_probe.cpp)
if(NOT CMAKE_CROSSCOMPILING)
  return()
endif()
set(EMDAVID_CROSS_REFERENCE "" CACHE PATH "Native build tree whose demo apps are the reference for tests/cross")
set(EMDAVID_CROSS_FRAMES 2 CACHE STRING "Frames per app in the bit-exact comparison under qemu")
set(EMDAVID_CROSS_SIZE 256x256 CACHE STRING "Frame size of the comparison (256x256: the ARM9 board's LCD)")
if(NOT EMDAVID_CROSS_REFERENCE)
  message(STATUS "tests/cross: EMDAVID_CROSS_REFERENCE not set, the bit-exact frame comparison is not registered")
  return()
endif()
list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " emulator)
file(RELATIVE_PATH rel ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR})
# The libm results measured to differ from x86-64's (docs/CROSS.md, "What is
# bit-exact"): glibc 2.36's aarch64 tanf is 1 ulp off on 181 of the probe's
# 544,370 arguments. They must still differ, so the list and the page stay true.
set(libm_known_different_aarch64 tanf)
list(JOIN libm_known_different_${CMAKE_SYSTEM_PROCESSOR} "," known_different)
add_test(NAME cross_${CMAKE_SYSTEM_PROCESSOR}_libm_matches_native
         COMMAND ${CMAKE_COMMAND} -DNATIVE=${EMDAVID_CROSS_REFERENCE}/${rel}/cross_libm_probe
                 -DCROSS=$<TARGET_FILE:cross_libm_probe> "-DEMULATOR=${emulator}" -DKNOWN_DIFFERENT=${known_different}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_output.cmake)
set_tests_properties(cross_${CMAKE_SYSTEM_PROCESSOR}_libm_matches_native PROPERTIES LABELS "cross" TIMEOUT 600)
get_property(apps GLOBAL PROPERTY EMDAVID_APPS)
foreach(app IN LISTS apps)
  # The reference app sits at the same place in the native tree.
  get_target_property(app_dir ${app} BINARY_DIR)
  file(RELATIVE_PATH rel ${PROJECT_BINARY_DIR} ${app_dir})
  add_test(NAME cross_${CMAKE_SYSTEM_PROCESSOR}_frames_bit_exact_${app}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/compare_frames.py
                   --native ${EMDAVID_CROSS_REFERENCE}/${rel}/$<TARGET_FILE_NAME:${app}>
                   --cross $<TARGET_FILE:${app}> --emulator "${emulator}"
                   --out ${CMAKE_CURRENT_BINARY_DIR}/frames/${app}
                   --frames ${EMDAVID_CROSS_FRAMES} --size ${EMDAVID_CROSS_SIZE})
  set_tests_properties(cross_${CMAKE_SYSTEM_PROCESSOR}_frames_bit_exact_${app} PROPERTIES LABELS "cross;integration"
                       TIMEOUT 600)
endforeach()
# What the reference tree must have built (tools/cross-build.sh builds these
# there first; a no-op when the native tree is complete).
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/reference_targets.txt "cross_libm_probe;${apps}\n")

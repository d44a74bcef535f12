cmake_minimum_required(VERSION 3.25)
project(emdavid LANGUAGES C CXX VERSION 0.1.0)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(EMDAVID_WERROR "Treat warnings as errors" ON)
option(EMDAVID_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(EMDAVID_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(EMDAVID_TESTS "Build the test suite" ON)
option(EMDAVID_BENCH "Build the benchmarks" ON)
option(EMDAVID_SVE "Build the simulation and verification environment (sve/: needs the build host's Mesa, libpng, OpenEXR, fmt; off in cross builds)" ON)
option(EMDAVID_PROGRAMS "Build the demo apps and the CLIs (apps/, tools/: need Draco, CLI11 and fmt for the target)" ON)
option(EMDAVID_SIZE_OPT "Optimise for size as the embedded target is built: -Os, a section per function and object, --gc-sections (tools/footprint.sh)" OFF)

find_package(Python3 3.11 REQUIRED COMPONENTS Interpreter)

# -ffp-contract=off: GCC fuses a*b+c into one FMA where the target has one
# (aarch64 by default), which rounds once instead of twice; frames must be the
# same bits on x86-64, armel and aarch64 (docs/CROSS.md).
add_compile_options(-Wall -Wextra -Wshadow -ffp-contract=off $<$<COMPILE_LANGUAGE:CXX>:-Wnon-virtual-dtor>)
if(EMDAVID_WERROR)
  add_compile_options(-Werror)
endif()
# GCC 12 reports -Wrestrict inside libstdc++'s std::string for `"x" + str`
# at -O2/-O3 (GCC bug 105651, fixed in 13): a false positive in the library.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(EMDAVID_SIZE_OPT)
  add_compile_options(-Os -ffunction-sections -fdata-sections)
  add_link_options(-Wl,--gc-sections)
endif()
if(EMDAVID_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# A fuzzing tree (tools/fuzz.sh) compiles all project code with libFuzzer's
# coverage instrumentation, so a fuzz target sees the branches of the
# decoders it calls, not only its own; only the fuzz targets link libFuzzer
# (emdavid_add_fuzz_target). Every other executable gets the coverage
# callbacks from the sanitizer runtime, hence EMDAVID_SANITIZE.
if(EMDAVID_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT EMDAVID_SANITIZE)
    message(FATAL_ERROR "EMDAVID_FUZZ=ON needs clang and EMDAVID_SANITIZE=ON (tools/fuzz.sh configures both)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Target-side libraries (gles_api, ddi, links) are firmware: no exceptions, no
# RTTI. They call this on their targets; host code keeps the full language.
function(emdavid_firmware target)
  target_compile_options(${target} PRIVATE -fno-exceptions -fno-rtti)
endfunction()

add_subdirectory(hw_regs)
add_subdirectory(cachesim)
add_subdirectory(emdavid_model)
add_subdirectory(host_emu)
add_subdirectory(wire)
add_subdirectory(ddi)
add_subdirectory(links)
add_subdirectory(gles_api)
if(EMDAVID_PROGRAMS)
  add_subdirectory(apps)
endif()
if(EMDAVID_SVE)
  add_subdirectory(sve)
endif()
if(EMDAVID_PROGRAMS)
  add_subdirectory(tools)
endif()
if(EMDAVID_TESTS)
  enable_testing()
  add_subdirectory(tests)
elseif(CMAKE_CROSSCOMPILING)
  # No GoogleTest for the target: a cross tree registers only the comparison
  # of its apps' frames, run under qemu, with the native build's (tests/cross).
  enable_testing()
  add_subdirectory(tests/cross)
endif()
if(EMDAVID_BENCH)
  add_subdirectory(bench)
endif()

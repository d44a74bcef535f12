# Differential conformance against Mesa (label `conformance`). The scene and
# API programs use only the Khronos headers and link the system SONAMEs
# libGLESv1_CM.so.1 / libEGL.so.1; ctest runs each twice in separate
# processes, plainly (Mesa llvmpipe) and with LD_LIBRARY_PATH at our shared
# libraries, and conform-compare judges the two runs. See README.md.
find_package(PNG REQUIRED)
find_library(CONFORM_SYSTEM_GLES1 NAMES GLESv1_CM REQUIRED NO_CMAKE_PATH NO_CMAKE_ENVIRONMENT_PATH)
find_library(CONFORM_SYSTEM_EGL NAMES EGL REQUIRED NO_CMAKE_PATH NO_CMAKE_ENVIRONMENT_PATH)

set(_scene_sources conform_scenes.cpp tolerances.cpp scene_util.cpp egl_session.cpp gl_ext.cpp png_io.cpp
    scenes_transform.cpp scenes_raster.cpp scenes_lighting.cpp scenes_arrays.cpp scenes_texture.cpp
    scenes_texenv.cpp scenes_fragment.cpp scenes_ext.cpp)
set(_api_sources conform_api.cpp egl_session.cpp gl_ext.cpp)

# Linked by full path, so that a CMake target of the same name (our shared
# libraries) can never stand in for the system's.
add_executable(conform-scenes ${_scene_sources})
target_compile_definitions(conform-scenes PRIVATE GL_GLEXT_PROTOTYPES)
target_link_libraries(conform-scenes PRIVATE PNG::PNG ${CONFORM_SYSTEM_GLES1} ${CONFORM_SYSTEM_EGL})
add_executable(conform-api ${_api_sources})
target_link_libraries(conform-api PRIVATE ${CONFORM_SYSTEM_GLES1} ${CONFORM_SYSTEM_EGL})
add_executable(conform-compare conform_compare.cpp png_io.cpp)
target_link_libraries(conform-compare PRIVATE PNG::PNG)

# Our stack: the same binaries with our shared libraries first on the
# library path (the ABI proof). Building the suite builds what it loads.
add_dependencies(conform-scenes emdavid_libgles emdavid_libegl)
add_dependencies(conform-api emdavid_libgles emdavid_libegl)
set(_ours_env "LD_LIBRARY_PATH=$<TARGET_FILE_DIR:emdavid_libgles>:$<TARGET_FILE_DIR:emdavid_libegl>")
# Every scene opens a display, so a run brings up the board ~120 times; the
# frames are 64x64 and the largest texture 32x32, so 8 MiB of graphics
# memory is plenty, and under ASan (which poisons the shadow of each
# allocation) it halves the run against the default 64 MiB (19 s vs 42 s).
list(APPEND _ours_env EMDAVID_BACKEND=inproc:gmem=8M)

# Mesa's llvmpipe, single-threaded so the run is deterministic and fits the
# CI's two cores. Under ASan the scene binary is instrumented but Mesa is
# not: LeakSanitizer would report Mesa's and LLVM's process-lifetime
# allocations (the JIT's code and the driver's screen cache are never freed
# by design), so leak detection is off for the Mesa runs only.
set(_mesa_env GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=1)
if(EMDAVID_SANITIZE)
  list(APPEND _mesa_env ASAN_OPTIONS=detect_leaks=0)
endif()

set(_run ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME conformance_render_mesa
         COMMAND ${CMAKE_COMMAND} -E env ${_mesa_env} $<TARGET_FILE:conform-scenes> --all --out ${_run}/mesa)
add_test(NAME conformance_render_ours
         COMMAND ${CMAKE_COMMAND} -E env ${_ours_env} $<TARGET_FILE:conform-scenes> --all --out ${_run}/ours)
add_test(NAME conformance_api_mesa
         COMMAND ${CMAKE_COMMAND} -E env ${_mesa_env} $<TARGET_FILE:conform-api> --out ${_run}/api_mesa.txt)
add_test(NAME conformance_api_ours
         COMMAND ${CMAKE_COMMAND} -E env ${_ours_env} $<TARGET_FILE:conform-api> --out ${_run}/api_ours.txt)
file(MAKE_DIRECTORY ${_run}/mesa ${_run}/ours ${_run}/failures)
set_tests_properties(conformance_render_mesa PROPERTIES FIXTURES_SETUP conform_mesa_frames)
set_tests_properties(conformance_render_ours PROPERTIES FIXTURES_SETUP conform_ours_frames)
set_tests_properties(conformance_api_mesa PROPERTIES FIXTURES_SETUP conform_mesa_api)
set_tests_properties(conformance_api_ours PROPERTIES FIXTURES_SETUP conform_ours_api)

add_test(NAME conformance_images
         COMMAND conform-compare images --mesa ${_run}/mesa --ours ${_run}/ours
                 --known-failures ${CMAKE_CURRENT_SOURCE_DIR}/known_failures_scenes.txt
                 --failures-dir ${_run}/failures)
set_tests_properties(conformance_images PROPERTIES FIXTURES_REQUIRED "conform_mesa_frames;conform_ours_frames")
add_test(NAME conformance_api
         COMMAND conform-compare api --mesa ${_run}/api_mesa.txt --ours ${_run}/api_ours.txt
                 --implementation-dependent ${CMAKE_CURRENT_SOURCE_DIR}/implementation_dependent.txt
                 --known-failures ${CMAKE_CURRENT_SOURCE_DIR}/known_failures_api.txt)
set_tests_properties(conformance_api PROPERTIES FIXTURES_REQUIRED "conform_mesa_api;conform_ours_api")

# docs/CONFORMANCE.md's feature table is generated from the scene and API
# tables and the known-failure lists; this fails when it is out of date
# (regenerate: python3 tests/conformance/gen_conformance_doc.py --write ...).
add_test(NAME conformance_doc_current
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gen_conformance_doc.py --check
                 --scenes-bin $<TARGET_FILE:conform-scenes> --api-bin $<TARGET_FILE:conform-api>
                 --doc ${PROJECT_SOURCE_DIR}/docs/CONFORMANCE.md)

set_tests_properties(conformance_render_mesa conformance_render_ours conformance_api_mesa conformance_api_ours
                     conformance_images conformance_api conformance_doc_current
                     PROPERTIES LABELS conformance TIMEOUT 300)

# No header of this folder may take a system header's name (it once held a
# features.h, which glibc's headers include everywhere): the folder stays
# usable as an include directory.
add_test(NAME conformance_headers_unshadowed
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_header_names.py
                 --system ${CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES} --dirs ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(conformance_headers_unshadowed PROPERTIES LABELS conformance)

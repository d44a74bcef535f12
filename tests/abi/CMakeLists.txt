# ABI tests: the shared libraries as an unmodified program sees them.
# surfaceless_gles1 is built against Debian's Mesa libraries and run on ours
# with only LD_LIBRARY_PATH; once more with Mesa's libGL.so.1 dlopen'ed, and
# once with it preloaded ahead of everything (our libraries still call their
# own functions); and on Mesa itself, which proves it is a normal program.
find_library(MESA_GLESV1_CM NAMES libGLESv1_CM.so.1 GLESv1_CM REQUIRED)
find_library(MESA_EGL NAMES libEGL.so.1 EGL REQUIRED)
find_library(MESA_GL NAMES libGL.so.1 GL REQUIRED)
add_executable(abi_surfaceless_gles1 surfaceless_gles1.c)
target_link_libraries(abi_surfaceless_gles1 PRIVATE ${MESA_GLESV1_CM} ${MESA_EGL} ${CMAKE_DL_LIBS})
set_target_properties(abi_surfaceless_gles1 PROPERTIES SKIP_BUILD_RPATH ON)
add_dependencies(abi_surfaceless_gles1 emdavid_libegl)

set(lib_dir $<TARGET_FILE_DIR:emdavid_libegl>)
# Mesa's libraries are not built with our sanitizers: let the runtime start
# after them and do not count their allocations as our leaks.
set(foreign_env ASAN_OPTIONS=verify_asan_link_order=0:detect_leaks=0)
set(ours_env LD_LIBRARY_PATH=${lib_dir} EMDAVID_BACKEND=inproc)
set(prog $<TARGET_FILE:abi_surfaceless_gles1>)
add_test(NAME abi_mesa_linked_program_runs_on_ours COMMAND ${CMAKE_COMMAND} -E env ${ours_env} ${prog} --expect-renderer emDavid)
add_test(NAME abi_mesa_linked_program_runs_on_ours_with_libgl_dlopened
         COMMAND ${CMAKE_COMMAND} -E env ${ours_env} ${foreign_env} ${prog} --dlopen-libgl --gl-via-getprocaddress --expect-renderer emDavid)
add_test(NAME abi_our_libraries_bind_their_own_symbols_with_libgl_preloaded
         COMMAND ${CMAKE_COMMAND} -E env ${ours_env} ${foreign_env} LD_PRELOAD=${MESA_GL}
                 ${prog} --gl-via-getprocaddress --expect-interposed --expect-renderer emDavid)
add_test(NAME abi_program_runs_on_mesa COMMAND ${CMAKE_COMMAND} -E env ${foreign_env} ${prog} --expect-renderer llvmpipe)
add_test(NAME abi_libraries_export_exactly_the_entry_point_list
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.py
                 --list ${PROJECT_SOURCE_DIR}/gles_api/entry_points.list
                 --gles $<TARGET_FILE:emdavid_libgles> --egl $<TARGET_FILE:emdavid_libegl>
                 --mesa-gles ${MESA_GLESV1_CM} --mesa-egl ${MESA_EGL})
set(san_cflags "")
if(EMDAVID_SANITIZE)
  set(san_cflags "-fsanitize=address,undefined")
endif()
add_test(NAME abi_install_and_build_with_pkg_config
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/surfaceless_gles1.c -DCC=${CMAKE_C_COMPILER}
                 "-DCFLAGS=${san_cflags}" -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(abi_mesa_linked_program_runs_on_ours abi_mesa_linked_program_runs_on_ours_with_libgl_dlopened
                     abi_our_libraries_bind_their_own_symbols_with_libgl_preloaded abi_program_runs_on_mesa
                     abi_libraries_export_exactly_the_entry_point_list abi_install_and_build_with_pkg_config
                     PROPERTIES LABELS "abi;integration" TIMEOUT 120)

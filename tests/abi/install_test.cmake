# cmake --install into a fresh prefix, then build a GLES 1.1 program with
# `pkg-config --cflags --libs glesv1_cm egl` against it (only the prefix's .pc
# files are visible) and run it with LD_LIBRARY_PATH=<prefix>/lib.
# -DBUILD -DPREFIX -DSOURCE -DCC -DCFLAGS (extra, e.g. sanitizers)
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${PREFIX} RESULT_VARIABLE r OUTPUT_QUIET)
if(r)
  message(FATAL_ERROR "cmake --install failed: ${r}")
endif()
foreach(f lib/libGLESv1_CM.so.1 lib/libGLESv1_CM.so lib/libEGL.so.1 lib/libEGL.so lib/emdavid/libemdavid_gles.a
          include/EGL/eglext_emdavid.h lib/pkgconfig/glesv1_cm.pc lib/pkgconfig/egl.pc)
  if(NOT EXISTS ${PREFIX}/${f})
    message(FATAL_ERROR "not installed: ${PREFIX}/${f}")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -E env PKG_CONFIG_LIBDIR=${PREFIX}/lib/pkgconfig PKG_CONFIG_PATH=
                        pkg-config --cflags --libs glesv1_cm egl
                OUTPUT_VARIABLE flags RESULT_VARIABLE r OUTPUT_STRIP_TRAILING_WHITESPACE)
if(r OR NOT flags MATCHES "-L${PREFIX}/lib")
  message(FATAL_ERROR "pkg-config failed (${r}): '${flags}'")
endif()
separate_arguments(flags UNIX_COMMAND "${flags}")
separate_arguments(extra UNIX_COMMAND "${CFLAGS}")
execute_process(COMMAND ${CC} ${extra} ${SOURCE} ${flags} -ldl -o ${PREFIX}/program RESULT_VARIABLE r ERROR_VARIABLE err)
if(r)
  message(FATAL_ERROR "building against the prefix failed: ${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env LD_LIBRARY_PATH=${PREFIX}/lib EMDAVID_BACKEND=inproc
                        ${PREFIX}/program --expect-renderer emDavid
                RESULT_VARIABLE r OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}")
if(r)
  message(FATAL_ERROR "the installed program failed (${r}): ${err}")
endif()
execute_process(COMMAND readelf -d ${PREFIX}/program OUTPUT_VARIABLE dyn)
if(NOT dyn MATCHES "libGLESv1_CM.so.1" OR NOT dyn MATCHES "libEGL.so.1")
  message(FATAL_ERROR "the program does not need libGLESv1_CM.so.1 and libEGL.so.1:\n${dyn}")
endif()

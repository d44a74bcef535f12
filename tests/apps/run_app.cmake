# Runs one demo executable at a small size and checks what it must leave:
# FRAMES PNGs and the statistics file(s). -DEXE=... -DOUT=... -DFRAMES=...
# -DEXPECT=relative/path;... (files that must exist under OUT)
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${EXE} --frames ${FRAMES} --size 96x64 --out ${OUT} RESULT_VARIABLE rc
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${EXE} exited with ${rc}: ${err}")
endif()
foreach(f IN LISTS EXPECT)
  if(NOT EXISTS ${OUT}/${f})
    message(FATAL_ERROR "${EXE} did not write ${OUT}/${f}")
  endif()
  file(SIZE ${OUT}/${f} size)
  if(size EQUAL 0)
    message(FATAL_ERROR "${OUT}/${f} is empty")
  endif()
endforeach()

# Checks that a demo app links only its own scene: of the scene factories
# (scenes::make_<scene>() of scenes/catalog.h for every scene in SCENES) it
# defines exactly SCENE's, and neither catalogue (scenes::make,
# scenes::make_demo), which would pull in every scene and its assets. The
# assets it carries are listed in the output.
#   cmake -DNM=... -DEXE=... -DSCENE=... "-DSCENES=a;b;..." -P links_one_scene.cmake
execute_process(COMMAND ${NM} -C --defined-only ${EXE} OUTPUT_VARIABLE syms RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NM} ${EXE} failed (${rc})")
endif()
set(found "")
foreach(s IN LISTS SCENES)
  string(FIND "${syms}" "scenes::make_${s}()" at)
  if(at GREATER_EQUAL 0)
    list(APPEND found ${s})
  endif()
endforeach()
if(NOT found STREQUAL SCENE)
  message(FATAL_ERROR "${EXE} links the scenes '${found}'; want only '${SCENE}'")
endif()
foreach(catalogue "scenes::make(std::" "scenes::make_demo(")
  string(FIND "${syms}" "${catalogue}" at)
  if(at GREATER_EQUAL 0)
    message(FATAL_ERROR "${EXE} links the catalogue ${catalogue}...), hence every scene")
  endif()
endforeach()
string(REGEX MATCHALL "scenes::asset::[a-z_]+" assets "${syms}")
list(REMOVE_DUPLICATES assets)
message(STATUS "${EXE}: scene ${SCENE}, assets ${assets}")

# The test suite. Each area keeps its tests in its own subfolder; labels:
# unit (GoogleTest), fuzz (corpus replay), integration (whole stack), docs.
include(${PROJECT_SOURCE_DIR}/cmake/EmdavidTesting.cmake)
set(areas hw_regs cachesim emdavid_model host_emu ddi gles_api abi apps fuzz robustness conformance
    wire links board flash usb cross bench)
if(EMDAVID_SVE)
  list(APPEND areas sve)
endif()
foreach(area IN LISTS areas)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

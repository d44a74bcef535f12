# apps tests: meshes and the shared app code (unit), and each demo program
# run for 2 frames at 96x64 through the whole stack (integration).
find_package(PNG REQUIRED)
emdavid_add_gtest(apps_tests
  SOURCES test_meshes.cpp test_common.cpp
  LIBS emdavid_scenes emdavid_app_common PNG::PNG)
target_include_directories(apps_tests PRIVATE ${PROJECT_SOURCE_DIR}/apps/scenes/src)

foreach(exe emdavid-flat emdavid-gouraud emdavid-textured emdavid-litmesh)
  add_test(NAME app_${exe}_two_frames
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${exe}> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out_${exe}
                   -DFRAMES=2 "-DEXPECT=frame_0000.png;frame_0001.png;stats.json"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_app.cmake)
  set_tests_properties(app_${exe}_two_frames PROPERTIES LABELS integration)
endforeach()

set(_demo_expect summary.json summary.txt)
foreach(scene flat_shaded gouraud textured lit_mesh)
  list(APPEND _demo_expect ${scene}/frame_0000.png ${scene}/frame_0001.png ${scene}/stats.json)
endforeach()
add_test(NAME tool_emdavid_demo_two_frames
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:emdavid-demo> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out_demo
                 -DFRAMES=2 "-DEXPECT=${_demo_expect}" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_app.cmake)
set_tests_properties(tool_emdavid_demo_two_frames PROPERTIES LABELS integration)

# Golden frames of every demo scene, bit for bit (see golden_test.cpp for the
# regeneration command). Its own main takes --regenerate.
add_executable(golden_tests golden_test.cpp)
target_link_libraries(golden_tests PRIVATE GTest::gtest emdavid_scenes emdavid_app_common PNG::PNG)
target_compile_definitions(golden_tests PRIVATE EMDAVID_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
gtest_discover_tests(golden_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS integration)

# apps tests: the Draco assets, the PNG encoder and the shared app code
# (unit), each demo program run for 2 frames at 256x256 through the whole
# stack, the main job, and the golden frames (integration).
find_package(PNG REQUIRED)   # the reference decoder the encoder is checked against
find_package(ZLIB REQUIRED)  # the reference inflater
find_package(nlohmann_json 3 REQUIRED)  # parses stats.json back
add_library(apps_test_png STATIC png_reader.cpp)  # the one libpng reader of these tests
target_link_libraries(apps_test_png PUBLIC PNG::PNG)
emdavid_add_gtest(apps_tests
  SOURCES test_assets.cpp test_common.cpp test_png.cpp
  LIBS emdavid_scenes emdavid_app_common apps_test_png ZLIB::ZLIB nlohmann_json::nlohmann_json)
# The decoder and the generated asset declarations (apps/ private headers).
target_include_directories(apps_tests PRIVATE ${PROJECT_SOURCE_DIR}/apps/scenes/src ${PROJECT_BINARY_DIR}/apps/assets)
target_compile_definitions(apps_tests PRIVATE EMDAVID_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
                           EMDAVID_ASSET_DIR="${PROJECT_SOURCE_DIR}/apps/assets"
                           EMDAVID_APPS_EXR=$<BOOL:${EMDAVID_APPS_EXR}>)
if(EMDAVID_APPS_EXR)  # reads the EXR writer's output back
  find_package(OpenEXR CONFIG REQUIRED)
  target_link_libraries(apps_tests PRIVATE OpenEXR::OpenEXR)
endif()

get_property(_apps GLOBAL PROPERTY EMDAVID_APPS)
get_property(_scenes GLOBAL PROPERTY EMDAVID_APP_SCENES)
foreach(exe scene IN ZIP_LISTS _apps _scenes)
  add_test(NAME app_${exe}_links_only_its_scene
           COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DEXE=$<TARGET_FILE:${exe}> -DSCENE=${scene} "-DSCENES=${_scenes}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/links_one_scene.cmake)
  set_tests_properties(app_${exe}_links_only_its_scene PROPERTIES LABELS unit)
  add_test(NAME app_${exe}_two_frames_256x256
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${exe}> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out_${exe}
                   -DFRAMES=2 -DSIZE=256x256 "-DEXPECT=frame_0000.png;frame_0001.png;stats.json"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_app.cmake)
  set_tests_properties(app_${exe}_two_frames_256x256 PROPERTIES LABELS integration)
endforeach()

set(_demo_expect summary.json summary.txt)
foreach(scene IN LISTS _scenes)
  list(APPEND _demo_expect ${scene}/frame_0000.png ${scene}/frame_0001.png ${scene}/stats.json)
endforeach()
add_test(NAME tool_emdavid_demo_two_frames
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:emdavid-demo> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out_demo
                 -DFRAMES=2 -DSIZE=96x64 "-DEXPECT=${_demo_expect}" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_app.cmake)
set_tests_properties(tool_emdavid_demo_two_frames PROPERTIES LABELS integration)

# Golden frames of every demo scene, bit for bit (see golden_test.cpp for the
# regeneration command). Its own main takes --regenerate.
add_executable(golden_tests golden_test.cpp)
target_link_libraries(golden_tests PRIVATE GTest::gtest emdavid_scenes emdavid_app_common apps_test_png)
target_compile_definitions(golden_tests PRIVATE EMDAVID_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
gtest_discover_tests(golden_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS integration)

# sve/verify: frame and counter comparison of emDavid against simDavid
# (README.md). sve_image is apart so the replay writes frames with the same
# codec without linking the comparison.
find_package(PNG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

add_library(sve_image STATIC src/image.cpp)
target_include_directories(sve_image PUBLIC include)
target_link_libraries(sve_image PRIVATE PNG::PNG OpenEXR::OpenEXR)

add_library(sve_verify STATIC src/metrics.cpp src/heatmap.cpp src/counters.cpp src/bisect.cpp src/replay_run.cpp
                              src/verify.cpp src/report.cpp)
target_include_directories(sve_verify PUBLIC include)
target_link_libraries(sve_verify PUBLIC sve_image nlohmann_json::nlohmann_json)
if(TARGET sve-replay)
  # The build's sve-replay, for a sve-verify run from elsewhere (installed: beside it or on PATH).
  target_compile_definitions(sve_verify PRIVATE SVE_VERIFY_REPLAY_PATH="$<TARGET_FILE:sve-replay>")
endif()

add_executable(sve-verify tools/sve_verify_main.cpp)
target_link_libraries(sve-verify PRIVATE sve_verify CLI11::CLI11)

# sve-scenes: the demo scenes (apps/' emdavid_scenes, which links no GL)
# against the system SONAMEs instead of our libraries, and the stiff scenes,
# so the tracer shim can record them (scenes/sve_scenes_main.cpp).
if(NOT TARGET emdavid_scenes)
  message(FATAL_ERROR "sve/ needs apps/ (EMDAVID_PROGRAMS=ON) for the demo scenes of sve-scenes")
endif()
find_library(SVE_SYSTEM_GLES1 NAMES GLESv1_CM REQUIRED NO_CMAKE_PATH NO_CMAKE_ENVIRONMENT_PATH)
find_library(SVE_SYSTEM_EGL NAMES EGL REQUIRED NO_CMAKE_PATH NO_CMAKE_ENVIRONMENT_PATH)
add_executable(sve-scenes scenes/sve_scenes_main.cpp scenes/stiff_scenes.cpp)
target_link_libraries(sve-scenes PRIVATE emdavid_scenes sve_image ${SVE_SYSTEM_GLES1} ${SVE_SYSTEM_EGL})

# sve/replay: plays SVE traces on a target (README.md).
#   sve_replay  the replay loop, sve::Target and the mesa/emdavid/simdavid targets
#   sve-replay  the command line
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

add_library(sve_replay STATIC src/replay.cpp src/targets.cpp src/egl_target.cpp src/simdavid_target.cpp)
target_include_directories(sve_replay PUBLIC include PRIVATE src)
target_link_libraries(sve_replay PUBLIC sve_trace PRIVATE simdavid hw_regs fmt::fmt ${CMAKE_DL_LIBS})
# The emdavid target loads this build's own libraries by default; building
# the replay builds them.
target_compile_definitions(sve_replay PRIVATE SVE_EMDAVID_LIB_DIR="$<TARGET_FILE_DIR:emdavid_libgles>")
add_dependencies(sve_replay emdavid_libgles emdavid_libegl)

add_executable(sve-replay tools/sve_replay.cpp)
target_link_libraries(sve-replay PRIVATE sve_replay sve_image fmt::fmt nlohmann_json::nlohmann_json CLI11::CLI11)

# Benchmark commands (never part of ctest): JSON on stdout, table in
# docs/PERFORMANCE.md, raw results in bench/results/.
find_package(nlohmann_json 3 REQUIRED)
add_executable(emdavid-bench emdavid_bench.cpp bench_scenes.cpp)
target_link_libraries(emdavid-bench PRIVATE links emdavid_app_common nlohmann_json::nlohmann_json)

# The Mesa-peer benchmark. The runner links only the Khronos SONAMEs
# (libGLESv1_CM.so.1, libEGL.so.1 of the system), never our static
# libraries, so the environment alone decides whose GL it runs: ours via
# LD_LIBRARY_PATH=<build>/lib, Mesa's otherwise (emdavid_scenes links no GL).
find_library(EMDAVID_SYSTEM_GLES NAMES GLESv1_CM REQUIRED)
find_library(EMDAVID_SYSTEM_EGL NAMES EGL REQUIRED)
add_executable(emdavid-bench-peer-runner peer_runner.cpp peer_scenes.cpp)
target_include_directories(emdavid-bench-peer-runner PRIVATE ${PROJECT_SOURCE_DIR}/gles_api/include)
target_link_libraries(emdavid-bench-peer-runner PRIVATE emdavid_scenes ${EMDAVID_SYSTEM_GLES} ${EMDAVID_SYSTEM_EGL}
                      nlohmann_json::nlohmann_json)

add_executable(emdavid-bench-peer emdavid_bench_peer.cpp)
target_include_directories(emdavid-bench-peer PRIVATE ${PROJECT_SOURCE_DIR}/apps/scenes/include)
target_link_libraries(emdavid-bench-peer PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(emdavid-bench-peer PRIVATE
  EMDAVID_PEER_RUNNER="$<TARGET_FILE:emdavid-bench-peer-runner>"
  EMDAVID_PEER_LIB_DIR="$<TARGET_FILE_DIR:emdavid_libgles>")
add_dependencies(emdavid-bench-peer emdavid-bench-peer-runner emdavid_libgles emdavid_libegl)

# cachesim's benchmark: the library against its straightforward peer
# (docs/PERFORMANCE.md "cachesim").
add_executable(cachesim-bench cachesim_bench.cpp cachesim_peer.cpp cachesim_workload.cpp)
target_link_libraries(cachesim-bench PRIVATE cachesim nlohmann_json::nlohmann_json)

# The board-link benchmark: every demo app over the socket link to
# emdavid-board vs the in-process link (docs/PERFORMANCE.md "Board link").
find_package(CLI11 CONFIG REQUIRED)
get_property(_bench_apps GLOBAL PROPERTY EMDAVID_APPS)
set(_bench_app_paths "")
foreach(app IN LISTS _bench_apps)
  list(APPEND _bench_app_paths "$<TARGET_FILE:${app}>")
endforeach()
list(JOIN _bench_app_paths "|" _bench_app_paths)
add_executable(emdavid-board-bench board_link_bench.cpp)
target_link_libraries(emdavid-board-bench PRIVATE board_launch CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(emdavid-board-bench PRIVATE "EMDAVID_BENCH_APPS=\"${_bench_app_paths}\""
                           EMDAVID_BENCH_BOARD="$<TARGET_FILE:emdavid-board>")
add_dependencies(emdavid-board-bench emdavid-board ${_bench_apps})

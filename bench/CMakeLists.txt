# Benchmark commands (never part of ctest): JSON on stdout, table in
# docs/PERFORMANCE.md, raw results in bench/results/.
find_package(nlohmann_json 3 REQUIRED)
add_executable(emdavid-bench emdavid_bench.cpp bench_scenes.cpp)
target_link_libraries(emdavid-bench PRIVATE links emdavid_app_common nlohmann_json::nlohmann_json)

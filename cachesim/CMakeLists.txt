# cachesim: trace-driven cache simulator (README.md). The library has no
# dependency on the rest of the stack; emdavid_model links it for its caches.
add_library(cachesim STATIC src/cache.cpp src/config.cpp src/trace.cpp src/system.cpp)
target_include_directories(cachesim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(cachesim PUBLIC cxx_std_20)
# The miss path runs once per model cache miss and per trace record; keep it
# optimised in RelWithDebInfo too, as emdavid_model does for its span loops.
target_compile_options(cachesim PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)

# The command-line tool: option parsing (native and Dinero IV flags) and the
# reports live in a library so that the tests can check them.
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
add_library(cachesim_tool STATIC tool/options.cpp tool/report.cpp tool/run.cpp)
target_include_directories(cachesim_tool PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tool)
target_link_libraries(cachesim_tool PUBLIC cachesim PRIVATE nlohmann_json::nlohmann_json)
add_executable(cachesim_cli tool/main.cpp)
set_target_properties(cachesim_cli PROPERTIES OUTPUT_NAME cachesim)
target_link_libraries(cachesim_cli PRIVATE cachesim_tool CLI11::CLI11)

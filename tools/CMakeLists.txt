# tools: host command-line programs (full C++). emdavid-demo is the main job:
# every demo scene through the whole stack, with a summary of the figures.
find_package(nlohmann_json 3 REQUIRED)
add_executable(emdavid-demo emdavid-demo/main.cpp)
target_link_libraries(emdavid-demo PRIVATE emdavid_app_common emdavid_scenes nlohmann_json::nlohmann_json)
target_include_directories(emdavid-demo PRIVATE ${PROJECT_SOURCE_DIR}/bench)  # bench_stats.h: the one median
# emdavid-boards: the boards this host reaches (USB listing, HELLO); on links.
add_subdirectory(emdavid-boards)
# emdavid-flash: images onto a board's flash, two slots, verified before activation.
add_subdirectory(emdavid-flash)

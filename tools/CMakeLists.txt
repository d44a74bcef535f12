# tools: host command-line programs (full C++). emdavid-demo is the main job:
# every demo scene through the whole stack, with a summary of the figures.
add_executable(emdavid-demo emdavid-demo/main.cpp)
target_link_libraries(emdavid-demo PRIVATE emdavid_app_common emdavid_scenes)

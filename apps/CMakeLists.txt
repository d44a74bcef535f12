# apps: the demo programs (host C++; plain GLES 1.1 + EGL through emdavid_gles).
#   emdavid_scenes      the scenes as a library (also run by tools/ and bench/)
#   emdavid_app_common  options, EGL session, frame loop, PNG/JSON writers
#   emdavid-<scene>     one executable per scene
find_package(PNG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(emdavid_scenes STATIC scenes/src/mesh.cpp scenes/src/scenes.cpp)
target_include_directories(emdavid_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/scenes/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/scenes/src)
target_link_libraries(emdavid_scenes PUBLIC emdavid_gles)

add_library(emdavid_app_common STATIC common/src/common.cpp)
target_include_directories(emdavid_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common/include)
target_link_libraries(emdavid_app_common PUBLIC emdavid_scenes emdavid_gles nlohmann_json::nlohmann_json PRIVATE PNG::PNG)

foreach(pair flat:flat_shaded gouraud:gouraud textured:textured litmesh:lit_mesh)
  string(REPLACE ":" ";" pair ${pair})
  list(GET pair 0 exe)
  list(GET pair 1 scene)
  add_executable(emdavid-${exe} common/src/scene_app.cpp)
  target_compile_definitions(emdavid-${exe} PRIVATE EMDAVID_SCENE="${scene}")
  target_link_libraries(emdavid-${exe} PRIVATE emdavid_app_common)
endforeach()

# host_emu: the emulated board (host C++). May include hw_regs and the device
# models; nothing on the target side includes it except links/.
add_library(host_emu STATIC src/board.cpp)
target_include_directories(host_emu PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(host_emu PUBLIC hw_regs emdavid_model)

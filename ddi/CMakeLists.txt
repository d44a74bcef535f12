# ddi: the emDavid device driver (firmware style: no exceptions, no RTTI, no
# allocation after init). May include hw_regs and the C/C++ runtime only.
add_library(ddi STATIC
  src/device.cpp
  src/link.cpp
  src/state_words.cpp
  src/texture_heap.cpp
  src/vertex_pack.cpp)
target_include_directories(ddi PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ddi PUBLIC hw_regs)
emdavid_firmware(ddi)

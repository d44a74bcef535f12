# emdavid_model: the register-accurate rasterizer. The texture/combiner/cache/
# timing modules live in the same src/ folder, so the sources are globbed.
file(GLOB EMDAVID_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(emdavid_model STATIC ${EMDAVID_MODEL_SOURCES})
target_include_directories(emdavid_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(emdavid_model PUBLIC hw_regs cachesim)
# The span loops are the hot path of every emulated frame; keep them optimised
# even in RelWithDebInfo (which is -O2 already) and allow the vectoriser.
target_compile_options(emdavid_model PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)

# hw_regs: the register descriptions and their generated views. Everything that
# names a register includes the generated headers from here; nothing else
# spells an offset.
set(HW_REGS_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/include)
set(HW_REGS_DEVICES emdavid board)
set(_gen_headers "")
set(_gen_docs "")
foreach(dev IN LISTS HW_REGS_DEVICES)
  set(_desc ${CMAKE_CURRENT_SOURCE_DIR}/${dev}.toml)
  set(_hdr ${HW_REGS_GEN_DIR}/hw_regs/${dev}_regs.h ${HW_REGS_GEN_DIR}/hw_regs/${dev}_regs_table.h)
  set(_doc ${CMAKE_CURRENT_BINARY_DIR}/docs/${dev}.md)
  add_custom_command(
    OUTPUT ${_hdr} ${_doc}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gen_regs.py ${_desc}
            --include-dir ${HW_REGS_GEN_DIR} --doc ${_doc}
    DEPENDS ${_desc} ${CMAKE_CURRENT_SOURCE_DIR}/gen_regs.py
    COMMENT "hw_regs: generating ${dev} register views"
    VERBATIM)
  list(APPEND _gen_headers ${_hdr})
  list(APPEND _gen_docs ${_doc})
endforeach()
add_custom_target(hw_regs_gen DEPENDS ${_gen_headers} ${_gen_docs})

add_library(hw_regs INTERFACE)
add_dependencies(hw_regs hw_regs_gen)
target_include_directories(hw_regs INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include ${HW_REGS_GEN_DIR})

# The committed reference pages must equal what the description generates.
set(HW_REGS_GENERATED_DOCS ${_gen_docs} PARENT_SCOPE)
add_custom_target(regen_register_docs
  COMMAND ${CMAKE_COMMAND} -E copy ${_gen_docs} ${PROJECT_SOURCE_DIR}/docs/registers/
  DEPENDS hw_regs_gen
  COMMENT "copying generated register pages to docs/registers (review the diff)")

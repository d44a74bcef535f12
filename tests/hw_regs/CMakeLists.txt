# hw_regs: the committed reference pages match the descriptions, the generator
# refuses inconsistent descriptions, and the field helpers behave.
foreach(doc IN LISTS HW_REGS_GENERATED_DOCS)
  get_filename_component(_name ${doc} NAME_WE)
  add_test(NAME register_docs_${_name}_match_description
           COMMAND ${CMAKE_COMMAND} -E compare_files ${doc} ${PROJECT_SOURCE_DIR}/docs/registers/${_name}.md)
  set_tests_properties(register_docs_${_name}_match_description PROPERTIES LABELS docs)
endforeach()
add_test(NAME gen_regs_rejects_inconsistent_descriptions
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_gen_regs.py
                 ${PROJECT_SOURCE_DIR}/hw_regs/gen_regs.py)
set_tests_properties(gen_regs_rejects_inconsistent_descriptions PROPERTIES LABELS unit)
emdavid_add_gtest(hw_regs_tests SOURCES test_fields.cpp LIBS hw_regs)

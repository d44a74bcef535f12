# Test helpers shared by every tests/<area>/CMakeLists.txt.
#
#   emdavid_add_gtest(NAME SOURCES a.cpp ... LIBS lib ... [LABELS l ...])
#     a GoogleTest executable; each TEST becomes its own ctest case.
#   emdavid_add_fuzz_target(NAME SOURCE f.cpp CORPUS dir LIBS lib ...)
#     a libFuzzer entry point (LLVMFuzzerTestOneInput). With EMDAVID_FUZZ=ON
#     (clang) it links -fsanitize=fuzzer for campaigns (tools/fuzz.sh); in
#     every build it also links fuzz_replay_main so ctest replays the corpus.
find_package(GTest REQUIRED)
include(GoogleTest)

function(emdavid_add_gtest name)
  cmake_parse_arguments(A "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main ${A_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES LABELS unit
                       DISCOVERY_TIMEOUT 60)
  # gtest_discover_tests (CMake 3.25) re-splits PROPERTIES, so a list-valued
  # LABELS would lose all but its first label. Label the discovered tests from
  # a test include file that ctest reads after the discovery's own.
  if(A_LABELS)
    set(labels_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
    file(CONFIGURE OUTPUT ${labels_file} CONTENT [==[
foreach(t IN LISTS @name@_TESTS)
  set_tests_properties("${t}" PROPERTIES LABELS "unit;@A_LABELS@")
endforeach()
]==] @ONLY)
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_file})
  endif()
endfunction()

function(emdavid_add_fuzz_target name)
  cmake_parse_arguments(A "" "SOURCE;CORPUS" "LIBS" ${ARGN})
  add_executable(${name}_replay ${A_SOURCE} ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_replay_main.cpp)
  target_link_libraries(${name}_replay PRIVATE ${A_LIBS})
  add_test(NAME fuzz_corpus_${name} COMMAND ${name}_replay ${A_CORPUS})
  set_tests_properties(fuzz_corpus_${name} PROPERTIES LABELS "fuzz")
  if(EMDAVID_FUZZ)
    add_executable(${name}_fuzz ${A_SOURCE})
    target_compile_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
    target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${name}_fuzz PRIVATE ${A_LIBS})
  endif()
endfunction()

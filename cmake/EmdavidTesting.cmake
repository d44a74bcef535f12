# Test helpers shared by every tests/<area>/CMakeLists.txt.
#
#   emdavid_add_gtest(NAME SOURCES a.cpp ... LIBS lib ... [LABELS l ...])
#     a GoogleTest executable; each TEST becomes its own ctest case.
#   emdavid_add_fuzz_target(NAME SOURCE f.cpp CORPUS dir LIBS lib ...)
#     a libFuzzer entry point (LLVMFuzzerTestOneInput). In every build it
#     links fuzz_replay_main so ctest replays the corpus. With EMDAVID_FUZZ=ON
#     (tools/fuzz.sh's clang tree, where the top-level CMakeLists.txt compiles
#     all project code with -fsanitize=fuzzer-no-link, so the libraries the
#     target calls report their coverage too) NAME_fuzz also links libFuzzer
#     (-fsanitize=fuzzer) for campaigns, and the target and its corpus are
#     listed in <build>/fuzz_targets.tsv, where tools/fuzz.sh finds them.
find_package(GTest REQUIRED)
include(GoogleTest)
# One line per fuzz target: NAME<TAB>corpus directory (written anew by every configure).
set(EMDAVID_FUZZ_MANIFEST ${CMAKE_BINARY_DIR}/fuzz_targets.tsv)
if(EMDAVID_FUZZ)
  file(WRITE ${EMDAVID_FUZZ_MANIFEST} "")
endif()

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
    target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${name}_fuzz PRIVATE ${A_LIBS})
    file(APPEND ${EMDAVID_FUZZ_MANIFEST} "${name}\t${A_CORPUS}\n")
  endif()
endfunction()

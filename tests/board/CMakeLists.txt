# board tests: emdavid-board as a real process on a real socket.
#   board_protocol_tests  a hand-driven wire client: reply cache, each fault at the packet level, busy, signals,
#                         the board-side handshake (WAIT_IDLE, SUBMIT_VB); RemoteLink: one request per step
#   board_cli_tests       the command line: --help, bad options, socket takeover
#   board_stack_tests     the demo apps (whole GLES stack, another process) against the board: frames equal to
#                         the in-process link bit for bit, clients in turn, each fault seen by the driver
add_library(board_test_support STATIC board_process.cpp raw_client.cpp)
target_include_directories(board_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(board_test_support PUBLIC board_launch emdavid_wire hw_regs)
target_compile_definitions(board_test_support PUBLIC EMDAVID_BOARD_EXE="$<TARGET_FILE:emdavid-board>")
add_dependencies(board_test_support emdavid-board)

emdavid_add_gtest(board_protocol_tests SOURCES board_protocol_test.cpp board_handshake_test.cpp board_link_test.cpp
                  LIBS board_test_support links LABELS board)
emdavid_add_gtest(board_cli_tests SOURCES board_cli_test.cpp LIBS board_test_support LABELS board)

# The demo apps, as the apps folder lists them (global property EMDAVID_APPS).
get_property(_board_apps GLOBAL PROPERTY EMDAVID_APPS)
set(_board_app_paths "")
foreach(app IN LISTS _board_apps)
  list(APPEND _board_app_paths "$<TARGET_FILE:${app}>")
endforeach()
list(JOIN _board_app_paths "|" _board_app_paths)
get_property(_board_scenes GLOBAL PROPERTY EMDAVID_APP_SCENES)
list(JOIN _board_scenes "|" _board_scenes)
emdavid_add_gtest(board_stack_tests SOURCES board_stack_test.cpp LIBS board_test_support LABELS board integration)
target_compile_definitions(board_stack_tests PRIVATE "EMDAVID_APP_EXES=\"${_board_app_paths}\""
                           "EMDAVID_APP_SCENES=\"${_board_scenes}\""
                           EMDAVID_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
if(_board_apps)
  add_dependencies(board_stack_tests ${_board_apps})
endif()

# Flash: the NOR chip, the boot loader's layout and boot selection.
emdavid_add_gtest(flash_tests
  SOURCES nor_test.cpp boot_test.cpp
  LIBS host_emu
  LABELS flash)

# The board's flash requests and a power cut at every step of the update
# emdavid-flash runs, through the board's own request path in process
# (board_in_process.h).
emdavid_add_gtest(flash_power_cut_tests
  SOURCES power_cut_test.cpp service_test.cpp
  LIBS emdavid_flash_update board_server
  LABELS flash)

# emdavid-flash against real emdavid-board processes with --flash FILE; the
# process helpers are the board tests' (tests/board/board_process.h).
find_package(nlohmann_json 3 REQUIRED)
emdavid_add_gtest(flash_e2e_tests
  SOURCES flash_e2e_test.cpp
  LIBS board_test_support nlohmann_json::nlohmann_json
  LABELS flash integration)
target_compile_definitions(flash_e2e_tests PRIVATE EMDAVID_FLASH_EXE="$<TARGET_FILE:emdavid-flash>")
add_dependencies(flash_e2e_tests emdavid-board emdavid-flash)

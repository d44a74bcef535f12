emdavid_add_gtest(host_emu_tests
  SOURCES board_test.cpp inproc_link_test.cpp end_to_end_test.cpp
  LIBS host_emu links ddi
  LABELS host_emu)

emdavid_add_gtest(host_emu_tests
  SOURCES board_test.cpp inproc_link_test.cpp
  LIBS host_emu links
  LABELS host_emu)

emdavid_add_gtest(ddi_tests
  SOURCES init_test.cpp state_test.cpp vertex_test.cpp handshake_test.cpp heap_test.cpp pixels_test.cpp
          decoder_roundtrip_test.cpp
  LIBS ddi emdavid_model
  LABELS ddi)

emdavid_add_gtest(ddi_tests
  SOURCES init_test.cpp state_test.cpp vertex_test.cpp handshake_test.cpp heap_test.cpp pixels_test.cpp
          decoder_roundtrip_test.cpp render_target_test.cpp
  LIBS ddi emdavid_model
  LABELS ddi)

# The driver on the real model behind the in-process link: pixels against
# float references (render to texture, 16-bit targets, projective, cube maps).
emdavid_add_gtest(ddi_model_tests
  SOURCES on_model_test.cpp
  LIBS ddi links host_emu
  LABELS ddi)

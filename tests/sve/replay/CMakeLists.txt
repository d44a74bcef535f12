# Tests of sve/replay: the replay loop on traces written here with the
# sve_trace writer (test_replay), and the round trip of a real program
# traced on Mesa (test_round_trip).
emdavid_add_gtest(sve_replay_tests SOURCES test_replay.cpp trace_builder.cpp LIBS sve_replay sve_trace
                  LABELS sve)

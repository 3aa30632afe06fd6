# The tracker process's loop against the in-process plant, on the wire messages, without DDS.
vtt_add_test(tracker_loop_test
  SOURCES tracker_loop_test.cpp
  LIBS vtt::tracker_node vtt::closed_loop
  LABELS integration
  TIMEOUT 120)

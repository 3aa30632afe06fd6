vtt_add_test(tracker_node_unit_test
  SOURCES tube_intake_test.cpp
  LIBS vtt::tracker_node
  LABELS unit)

vtt_add_test(tracker_node_unit_test
  SOURCES tube_intake_test.cpp
  LIBS vtt::tracker_node
  LABELS unit)

vtt_add_test(tracker_markers_test
  SOURCES tracker_markers_test.cpp
  LIBS vtt::tracker_node vtt::closed_loop
  LABELS unit)

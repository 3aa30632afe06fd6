vtt_add_test(plant_node_unit_test
  SOURCES command_gate_test.cpp plant_controller_test.cpp tube_check_test.cpp
  LIBS vtt::plant_node vtt::tracker_node vtt::planner_node vtt::closed_loop
  LABELS unit)

vtt_add_test(plant_node_unit_test
  SOURCES command_gate_test.cpp plant_controller_test.cpp
  LIBS vtt::plant_node
  LABELS unit)

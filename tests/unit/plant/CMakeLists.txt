vtt_add_test(plant_node_unit_test
  SOURCES command_gate_test.cpp plant_controller_test.cpp tube_check_test.cpp
          defence_closed_loop_test.cpp
  LIBS vtt::plant_node vtt::tracker_node vtt::planner_node vtt::closed_loop vtt::scenario
  LABELS unit)
# The closed-loop test plans the reference tube from config/scenarios/reference.yaml.
target_compile_definitions(plant_node_unit_test PRIVATE VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The plant's worst case: parameters, applied vs declared disturbance, the tube's adversary.
vtt_add_test(plant_worst_case_node_unit_test
  SOURCES worst_case_plant_test.cpp
  LIBS vtt::plant_node vtt::scenario
  LABELS unit)
target_compile_definitions(plant_worst_case_node_unit_test PRIVATE
                           VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

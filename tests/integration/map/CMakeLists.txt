# The map stack in processes: vtt_map_server -> /map -> the planner, goals on /goal_pose.
vtt_add_test(vtt_map_planner_test
  SOURCES map_planner_test.cpp
  LIBS vtt::map_io vtt::dds vtt_launch_test_support
  LABELS integration dds TIMEOUT 400)
target_compile_definitions(vtt_map_planner_test PRIVATE
  VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VTT_PLANNER_EXE="$<TARGET_FILE:vtt_planner>"
  VTT_MAP_SERVER_EXE="$<TARGET_FILE:vtt_map_server>")
add_dependencies(vtt_map_planner_test vtt_planner vtt_map_server)
# Goal to goal through bringup/robot.launch.yaml (about 30 s: slow).
vtt_add_test(vtt_two_goals_test
  SOURCES two_goals_test.cpp
  LIBS vtt::dds vtt::node_runtime vtt_launch_test_support
  LABELS integration dds slow timing TIMEOUT 400)
set_tests_properties(vtt_two_goals_test PROPERTIES RESOURCE_LOCK vtt_control_loop)
target_compile_definitions(vtt_two_goals_test PRIVATE
  VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VTT_LAUNCH_EXE="$<TARGET_FILE:vtt_launch>")
add_dependencies(vtt_two_goals_test vtt_launch vtt_planner vtt_map_server vtt_tracker vtt_plant_exe)

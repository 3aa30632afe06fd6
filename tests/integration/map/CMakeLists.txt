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

# The planner process: exit statuses, messages, and the transient-local tube over both vendors.
vtt_add_test(vtt_planner_process_test
  SOURCES planner_process_test.cpp
  LIBS vtt::planner_node vtt_launch_test_support
  LABELS integration dds TIMEOUT 300)
target_compile_definitions(vtt_planner_process_test PRIVATE
  VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VTT_PLANNER_EXE="$<TARGET_FILE:vtt_planner>"
  VTT_FIGURE5_EXE="$<TARGET_FILE:vtt_figure5>")
add_dependencies(vtt_planner_process_test vtt_planner vtt_figure5)

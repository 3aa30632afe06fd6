# The plant process against a test participant that plays the tracker on the real topics.
vtt_add_test(vtt_plant_process_test
  SOURCES plant_process_test.cpp
  LIBS vtt::plant_node vtt_launch_test_support
  LABELS integration dds timing TIMEOUT 240)
target_compile_definitions(vtt_plant_process_test PRIVATE
  VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VTT_PLANT_EXE="$<TARGET_FILE:vtt_plant_exe>")
add_dependencies(vtt_plant_process_test vtt_plant_exe)

# Defence in depth: a rogue tracker peer against the real plant process (domains 100-109).
vtt_add_test(vtt_plant_defence_test
  SOURCES plant_defence_test.cpp
  LIBS vtt::plant_node vtt::planner_node vtt::closed_loop vtt_launch_test_support
  LABELS integration dds TIMEOUT 120)
target_compile_definitions(vtt_plant_defence_test PRIVATE
  VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VTT_PLANT_EXE="$<TARGET_FILE:vtt_plant_exe>")
add_dependencies(vtt_plant_defence_test vtt_plant_exe)

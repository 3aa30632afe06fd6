vtt_add_test(scenario_unit_test
  SOURCES scenario_loader_test.cpp tube_file_test.cpp
  LIBS vtt::scenario
  LABELS unit
  TIMEOUT 60)
# The shipped scenario files are read from the source tree.
target_compile_definitions(scenario_unit_test PRIVATE VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Unit tests of the launcher's parts (tools/launch): no processes started here.
vtt_add_test(vtt_launch_parser_test
  SOURCES launch_parser_test.cpp launch_scope_test.cpp substitution_test.cpp
  LIBS vtt::launcher LABELS unit TIMEOUT 60)
# launch_scope_test writes included files into a temp folder (the integration tests' helper).
target_include_directories(vtt_launch_parser_test PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/integration/launch)
vtt_add_test(vtt_launch_parts_test
  SOURCES line_buffer_test.cpp command_line_test.cpp run_outcome_test.cpp
          launch_options_test.cpp exec_resolver_test.cpp
  LIBS vtt::launcher LABELS unit TIMEOUT 60)
vtt_add_test(vtt_launch_timing_check_test
  SOURCES timing_check_test.cpp
  LIBS vtt::launcher LABELS unit TIMEOUT 60)
target_compile_definitions(vtt_launch_timing_check_test PRIVATE
  VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Bad configuration given to every executable that reads it (issue 7, "Bad input"): non-zero exit
# by itself, file:line and the key or value on stderr. An executable not built in this
# configuration (benchmarks off, no ROS 2 tools) is skipped, so its path is passed as "".
set(_vtt_config_readers
  PLANNER vtt_planner TRACKER vtt_tracker PLANT vtt_plant_exe LAUNCH vtt_launch DEMO vtt_demo
  FIGURE5 vtt_figure5 BENCH_PLANNER vtt_bench_planner BENCH_TRACKER vtt_bench_tracker
  DDS_PROBE dds_probe BAG vtt_bag)
vtt_add_test(vtt_config_errors_test
  SOURCES config_errors_test.cpp
  LIBS vtt_launch_test_support
  LABELS integration TIMEOUT 600)
target_compile_definitions(vtt_config_errors_test PRIVATE VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
while(_vtt_config_readers)
  list(POP_FRONT _vtt_config_readers _vtt_key _vtt_target)
  if(TARGET ${_vtt_target})
    target_compile_definitions(vtt_config_errors_test PRIVATE
      VTT_${_vtt_key}_EXE="$<TARGET_FILE:${_vtt_target}>")
    add_dependencies(vtt_config_errors_test ${_vtt_target})
  else()
    target_compile_definitions(vtt_config_errors_test PRIVATE VTT_${_vtt_key}_EXE="")
  endif()
endwhile()

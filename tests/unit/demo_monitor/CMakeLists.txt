vtt_add_test(demo_monitor_unit_test
  SOURCES launch_output_test.cpp run_summary_test.cpp
  LIBS vtt::demo_monitor
  LABELS unit)

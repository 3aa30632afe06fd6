vtt_add_test(demo_monitor_unit_test
  SOURCES run_summary_test.cpp
  LIBS vtt::demo_monitor
  LABELS unit)

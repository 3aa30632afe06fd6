# The comparison of issue 21: the pure pursuit's geometry, the run metrics, and one closed loop
# asserting the proof (no exits at the declared bound).
vtt_add_test(compare_trackers_unit_test
  SOURCES pure_pursuit_test.cpp run_metrics_test.cpp compare_loop_test.cpp
  LIBS vtt::compare_trackers
  LABELS unit)

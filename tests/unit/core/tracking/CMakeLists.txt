vtt_add_test(tracking_unit_test
  SOURCES
    hermite_spline_test.cpp
    flat_feedback_test.cpp
    tube_cover_test.cpp
    command_validator_test.cpp
    segment_duration_test.cpp
  LIBS vtt::tracking
  LABELS unit)

# Closed loop against the in-process plant; the reference tube is planned from
# config/scenarios/reference.yaml (read from the source tree).
vtt_add_test(tracking_closed_loop_test
  SOURCES closed_loop_test.cpp closed_loop_negative_test.cpp model_monitor_test.cpp
  LIBS vtt::closed_loop vtt::scenario
  LABELS unit
  TIMEOUT 120)
target_compile_definitions(tracking_closed_loop_test PRIVATE VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

vtt_add_test(tracking_closed_loop_slow_test
  SOURCES closed_loop_slow_test.cpp
  LIBS vtt::closed_loop vtt::scenario
  LABELS slow
  TIMEOUT 3600)
target_compile_definitions(tracking_closed_loop_slow_test PRIVATE VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

vtt_add_test(tracking_unit_test
  SOURCES
    hermite_spline_test.cpp
    flat_feedback_test.cpp
    tube_cover_test.cpp
  LIBS vtt::tracking
  LABELS unit)

vtt_add_test(tracking_closed_loop_test
  SOURCES closed_loop_test.cpp
  LIBS vtt::closed_loop
  LABELS unit)
target_link_libraries(tracking_closed_loop_test PRIVATE vtt::scenario)
target_compile_definitions(tracking_closed_loop_test PRIVATE VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

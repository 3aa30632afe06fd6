vtt_add_test(plant_unit_test
  SOURCES plant_test.cpp stop_model_test.cpp
  LIBS vtt::plant vtt::tracking
  LABELS unit)
# The worst case the plant simulates by default (disturbance and pose sensor).
vtt_add_test(plant_worst_case_unit_test
  SOURCES worst_case_test.cpp
  LIBS vtt::plant
  LABELS unit)

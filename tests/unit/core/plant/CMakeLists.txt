vtt_add_test(plant_unit_test
  SOURCES plant_test.cpp stop_model_test.cpp
  LIBS vtt::plant vtt::tracking
  LABELS unit)

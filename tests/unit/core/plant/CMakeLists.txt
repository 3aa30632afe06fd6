vtt_add_test(plant_unit_test
  SOURCES plant_test.cpp
  LIBS vtt::plant
  LABELS unit)

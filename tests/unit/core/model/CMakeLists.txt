vtt_add_test(dubins_car_test
  SOURCES dubins_car_test.cpp
  LIBS vtt::core
  LABELS unit)

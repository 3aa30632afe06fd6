vtt_add_test(interval_basic_test
  SOURCES interval_basic_test.cpp
  LIBS vtt::core
  LABELS unit)

vtt_add_test(figure_unit_test
  SOURCES figure_test.cpp
  LIBS vtt::figure PkgConfig::CAIRO
  LABELS unit
  TIMEOUT 60)

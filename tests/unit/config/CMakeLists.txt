# tests for components/config
vtt_add_test(vtt_config_node_test
  SOURCES config_node_test.cpp scalar_text_test.cpp
  LIBS vtt::config
  LABELS unit
  TIMEOUT 60)

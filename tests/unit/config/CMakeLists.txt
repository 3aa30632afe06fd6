# tests for components/config
vtt_add_test(vtt_config_node_test
  SOURCES config_node_test.cpp scalar_text_test.cpp
  LIBS vtt::config
  LABELS unit
  TIMEOUT 60)

vtt_add_test(vtt_config_parameter_test
  SOURCES parameter_file_test.cpp parameter_table_test.cpp
  LIBS vtt::config
  LABELS unit
  TIMEOUT 60)

vtt_add_test(vtt_config_ros_arguments_test
  SOURCES ros_arguments_test.cpp
  LIBS vtt::config
  LABELS unit
  TIMEOUT 60)

vtt_add_test(vtt_config_log_test
  SOURCES log_format_test.cpp logger_test.cpp
  LIBS vtt::config
  LABELS unit
  TIMEOUT 60)

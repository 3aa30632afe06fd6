vtt_add_test(dds_transport_config_test
  SOURCES qos_profiles_test.cpp topic_name_test.cpp
  LIBS vtt::dds_transport
  LABELS unit dds
  TIMEOUT 60)
target_compile_definitions(dds_transport_config_test PRIVATE VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

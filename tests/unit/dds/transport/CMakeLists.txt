vtt_add_test(dds_transport_config_test
  SOURCES qos_profiles_test.cpp topic_name_test.cpp
  LIBS vtt::dds_transport
  LABELS unit dds
  TIMEOUT 60)
target_compile_definitions(dds_transport_config_test PRIVATE VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Real participants in one process (each vendor on its own domain id; the Cyclone heap test
# shares the Cyclone one: tests of one executable run in turn).
vtt_add_test(dds_participant_test
  SOURCES participant_test.cpp cyclonedds_heap_test.cpp
  LIBS vtt::dds vtt::dds_probe_samples
  LABELS unit dds
  TIMEOUT 120)
target_compile_definitions(dds_participant_test PRIVATE VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# vtt::ros2: type hashes, .msg parsing, rosbag2 schema text.
vtt_add_test(ros2_type_hash_test
  SOURCES type_hash_test.cpp
  LIBS vtt::ros2
  LABELS unit)

vtt_add_test(ros2_message_definitions_test
  SOURCES message_definitions_test.cpp msg_spec_test.cpp
  LIBS vtt::ros2
  LABELS unit)
target_compile_definitions(ros2_message_definitions_test PRIVATE
  VTT_TEST_IDL_ROOT="${PROJECT_SOURCE_DIR}/idl")

vtt_add_test(ros2_mcap_test
  SOURCES mcap_test.cpp
  LIBS vtt::ros2_mcap
  LABELS unit)

# Decodes payloads in Fast DDS's encoding (dds::serialize; Cyclone's bytes differ only in tail
# padding, see tests/unit/dds/messages/cross_vendor_cdr_test).
vtt_add_test(ros2_dynamic_message_test
  SOURCES dynamic_message_test.cpp
  LIBS vtt::ros2 vtt::dds
  LABELS unit)
target_include_directories(ros2_dynamic_message_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/interop)

vtt_add_test(ros2_qos_yaml_test
  SOURCES qos_yaml_test.cpp
  LIBS vtt::ros2_bag
  LABELS unit)

vtt_add_test(ros2_rviz_config_test
  SOURCES rviz_config_test.cpp
  LIBS vtt::dds_transport vtt::config yaml-cpp
  LABELS unit)
target_compile_definitions(ros2_rviz_config_test PRIVATE VTT_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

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

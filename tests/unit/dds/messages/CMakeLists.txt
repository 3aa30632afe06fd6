# Message layer: validation, per-vendor type support (round trips, golden bytes), cross-vendor
# byte identity, and .msg <-> wire IDL conformance.
vtt_add_test(messages_validate_test
  SOURCES validate_test.cpp
  LIBS vtt::messages GTest::gmock
  LABELS unit)

vtt_add_test(fastdds_type_support_test
  SOURCES fastdds_type_support_test.cpp
  LIBS vtt::dds_fastdds_types
  LABELS unit dds)

vtt_add_test(cyclonedds_type_support_test
  SOURCES cyclonedds_type_support_test.cpp
  LIBS vtt::dds_cyclonedds_types
  LABELS unit dds)

# Links both vendors' type libraries; its sources include vendor-neutral headers only.
vtt_add_test(cross_vendor_cdr_test
  SOURCES cross_vendor_cdr_test.cpp
  LIBS vtt::dds_fastdds_types vtt::dds_cyclonedds_types
  LABELS unit dds)

# A real Cyclone participant (loopback only): serialize() equals the writer's serialized data.
vtt_add_test(cyclonedds_serdata_test
  SOURCES cyclonedds_serdata_test.cpp
  LIBS vtt::dds_cyclonedds_types
  LABELS unit dds
  TIMEOUT 60)

# .msg <-> wire IDL: Debian's rosidl translates every .msg (vtt_msgs' and the upstream copies in
# idl/ros2_reference) and the script compares member by member with idl/<pkg>/msg/<T>.idl.
set(_vtt_check_msg_idl /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/idl/check_msg_idl.py
    --idl-root ${PROJECT_SOURCE_DIR}/idl)
add_test(NAME msg_idl_conformance
  COMMAND ${_vtt_check_msg_idl} --out ${CMAKE_CURRENT_BINARY_DIR}/rosidl ${VTT_IDL_TYPES})
# The comparison itself must be able to fail: deliberate differences are detected.
add_test(NAME msg_idl_conformance_self_test
  COMMAND ${_vtt_check_msg_idl} --out ${CMAKE_CURRENT_BINARY_DIR}/rosidl_self_test --self-test
          geometry_msgs/msg/Pose rmw_dds_common/msg/Gid)
set_tests_properties(msg_idl_conformance msg_idl_conformance_self_test PROPERTIES
  LABELS unit TIMEOUT 120)

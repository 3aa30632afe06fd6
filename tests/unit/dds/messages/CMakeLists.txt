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

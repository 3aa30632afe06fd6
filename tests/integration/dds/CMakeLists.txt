# Multi-process transport tests: dds_probe processes on both vendors, loopback only. Each test
# binary uses its own DDS domain ids, so ctest -j runs them side by side with each other and
# with the other components' process tests (which use 71.., 141-154, 191-195, 231, and
# 100-199 at random for the launch SHM test). Transport ids: 200-203 interop, 204-207 QoS
# events, 208-209 shutdown, 210-211 the in-process participant test (tests/unit/dds).
add_library(vtt_dds_probe_test_support STATIC probe_process.cpp probe_test_support.cpp)
target_link_libraries(vtt_dds_probe_test_support PRIVATE vtt::warnings)
target_include_directories(vtt_dds_probe_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(vtt_dds_probe_test_support PUBLIC
  VTT_DDS_PROBE="$<TARGET_FILE:dds_probe>" VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(vtt_dds_probe_test_support dds_probe)

vtt_add_test(dds_interop_test
  SOURCES dds_interop_test.cpp
  LIBS vtt_dds_probe_test_support vtt::messages
  LABELS integration dds
  TIMEOUT 600)
vtt_add_test(dds_qos_events_test
  SOURCES dds_qos_events_test.cpp
  LIBS vtt_dds_probe_test_support
  LABELS integration dds slow
  TIMEOUT 900)
vtt_add_test(dds_shutdown_test
  SOURCES dds_shutdown_test.cpp
  LIBS vtt_dds_probe_test_support
  LABELS integration dds
  TIMEOUT 120)
vtt_add_test(dds_large_tube_test SOURCES dds_large_tube_test.cpp LIBS vtt_dds_probe_test_support LABELS integration dds TIMEOUT 300)

# vtt_launch with real processes: a fake node that prints, exits, crashes and ignores signals.
vtt_add_executable(vtt_fake_node SOURCES fake_node.cpp)

add_library(vtt_launch_test_support STATIC launcher_process.cpp)
target_link_libraries(vtt_launch_test_support PRIVATE vtt::warnings)
target_compile_definitions(vtt_launch_test_support PUBLIC
  VTT_LAUNCH_EXE="$<TARGET_FILE:vtt_launch>"
  VTT_FAKE_NODE_DIR="$<TARGET_FILE_DIR:vtt_fake_node>")

vtt_add_test(vtt_launch_run_test
  SOURCES launch_run_test.cpp
  LIBS vtt_launch_test_support LABELS integration TIMEOUT 120)
# The dry run of bringup/two_robots.launch.yaml reads the source tree's bringup/ and config/.
target_compile_definitions(vtt_launch_run_test PRIVATE VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
vtt_add_test(vtt_launch_shutdown_test
  SOURCES launch_shutdown_test.cpp
  LIBS vtt_launch_test_support LABELS integration TIMEOUT 180)
add_dependencies(vtt_launch_run_test vtt_launch vtt_fake_node)
add_dependencies(vtt_launch_shutdown_test vtt_launch vtt_fake_node)

# Shared-memory clean-up after a Fast DDS node is SIGKILLed (needs fastdds-tools at run time).
vtt_add_executable(vtt_fake_fastdds_node SOURCES fake_fastdds_node.cpp LIBS fastrtps)
vtt_add_test(vtt_launch_fastdds_shm_test
  SOURCES launch_fastdds_shm_test.cpp
  LIBS vtt_launch_test_support LABELS integration dds TIMEOUT 120)
add_dependencies(vtt_launch_fastdds_shm_test vtt_launch vtt_fake_fastdds_node)

# Rogue publishers on the real topics while planner, tracker and plant run as real processes:
# every bad tube and command must be refused with a diagnostic, every process keeps running and
# the robot stays in the real tube. One binary, one ctest per vendor mix, DDS domains 170-179
# (domain_lease.hpp). Each run drives the robot to the goal (about 40 s): label slow. They hold
# the demo tests' resource lock vtt_control_loop (two control loops side by side on 2 cores
# miss deadlines; see tests/integration/demo).
if(NOT TARGET vtt::demo_monitor OR NOT TARGET vtt::tracker_node)
  return()  # built without the DDS backends
endif()
add_executable(vtt_rogue_test rogue_test.cpp rogue_cases.cpp)
target_link_libraries(vtt_rogue_test PRIVATE vtt::warnings GTest::gtest_main vtt::demo_monitor
                                             vtt::tracker_node vtt_launch_test_support)
target_compile_definitions(vtt_rogue_test PRIVATE VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(vtt_rogue_test vtt_demo)  # which depends on every node and vtt_launch
foreach(mix tubes_fastdds_commands_cyclonedds tubes_cyclonedds_commands_fastdds)
  add_test(NAME vtt_rogue_${mix}
    COMMAND vtt_rogue_test --gtest_filter=Vendors/RogueRun.*/${mix})
  set_tests_properties(vtt_rogue_${mix} PROPERTIES LABELS "integration;dds;slow;timing"
                                                   TIMEOUT 300 RESOURCE_LOCK vtt_control_loop)
endforeach()

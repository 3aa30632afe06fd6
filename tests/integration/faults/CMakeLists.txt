# Fault tests with the real processes (planner, tracker, plant) started by vtt_launch from
# bringup/test/faults.launch.yaml: a node killed, stalled or restarted mid-run, and the SIGINT
# shutdown. One binary, one ctest per case; each takes a DDS domain of 160-169 by lease
# (../plant/domain_lease.hpp). Like the demo tests they hold the resource lock vtt_control_loop:
# two runs side by side on this 2-core machine starve the plant (demo/CMakeLists.txt).
if(NOT TARGET vtt::demo_monitor OR NOT TARGET vtt::tracker_node OR NOT TARGET vtt_planner)
  return()
endif()
add_executable(vtt_faults_test
  fault_probe.cpp
  fault_run.cpp
  truth_motion.cpp
  tracker_fault_test.cpp
  planner_restart_test.cpp
  plant_fault_test.cpp
  shutdown_test.cpp
  assumption_test.cpp)
target_link_libraries(vtt_faults_test PRIVATE vtt::warnings GTest::gtest_main vtt::demo_monitor
                                              vtt::tracker_node vtt_launch_test_support)
target_compile_definitions(vtt_faults_test PRIVATE
  VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VTT_PLANT_EXE="$<TARGET_FILE:vtt_plant_exe>")
add_dependencies(vtt_faults_test vtt_launch vtt_planner vtt_tracker vtt_plant_exe)

# name | gtest filter | seconds (measured) -> label slow above ~20 s
set(faults_cases
  "kill_tracker_mixed|Vendors/TrackerKilled.*/mixed|slow"
  "kill_tracker_inverse|Vendors/TrackerKilled.*/inverse|slow"
  "stall_tracker|TrackerStalled.*|slow"
  "restart_planner|PlannerRestarted.*|slow"
  "kill_plant|PlantKilled.*|"
  "shutdown_mixed|Vendors/Shutdown.*/mixed|"
  "shutdown_fastdds|Vendors/Shutdown.*/fastdds|"
  "assumption_beyond_the_bounds|Bounds/AssumptionViolated.*|")
foreach(case IN LISTS faults_cases)
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 name)
  list(GET fields 1 filter)
  list(GET fields 2 speed)
  add_test(NAME vtt_faults_${name} COMMAND vtt_faults_test --gtest_filter=${filter})
  set(labels integration dds faults timing ${speed})
  set_tests_properties(vtt_faults_${name} PROPERTIES LABELS "${labels}"
                       TIMEOUT 300 RESOURCE_LOCK vtt_control_loop)
endforeach()

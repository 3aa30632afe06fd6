# The main demo as real processes. One binary, one ctest per vendor mix (and one for vtt_demo
# itself), each on its own DDS domain (domain_lease.hpp), so `ctest -j2` is safe; each takes
# about 35 s: label slow. They share the resource lock vtt_control_loop: two demos (eight
# processes) side by side on this 2-core machine starved the plant for up to 75 ms, long enough
# to miss the 80 ms command deadline that a nominal run must never miss; other tests still run
# next to them.
add_executable(vtt_demo_run_test demo_run_test.cpp)
target_link_libraries(vtt_demo_run_test PRIVATE vtt::warnings GTest::gtest_main vtt::demo_monitor
                                                vtt_launch_test_support)
target_compile_definitions(vtt_demo_run_test PRIVATE
  VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VTT_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  VTT_DEMO_EXE="$<TARGET_FILE:vtt_demo>")
add_dependencies(vtt_demo_run_test vtt_demo)  # which depends on every node
foreach(mix cyclonedds fastdds mixed depot)  # depot: about 65 s
  add_test(NAME vtt_demo_${mix}
    COMMAND vtt_demo_run_test --gtest_filter=Vendors/DemoRun.*/${mix})
  set_tests_properties(vtt_demo_${mix} PROPERTIES LABELS "integration;dds;slow;timing"
                                                  TIMEOUT 400 RESOURCE_LOCK vtt_control_loop)
endforeach()
add_test(NAME vtt_demo_program COMMAND vtt_demo_run_test --gtest_filter=DemoProgram.*)
set_tests_properties(vtt_demo_program PROPERTIES LABELS "integration;dds;slow;timing" TIMEOUT 400
                                                  RESOURCE_LOCK vtt_control_loop)

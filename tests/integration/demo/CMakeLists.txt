# The main demo as real processes. One binary, one ctest per vendor mix (and one for vtt_demo
# itself), so that `ctest -j2` runs them side by side; each takes about a minute: label slow.
add_executable(vtt_demo_run_test demo_run_test.cpp)
target_link_libraries(vtt_demo_run_test PRIVATE vtt::warnings GTest::gtest_main vtt::demo_monitor
                                                vtt_launch_test_support)
target_compile_definitions(vtt_demo_run_test PRIVATE
  VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VTT_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  VTT_DEMO_EXE="$<TARGET_FILE:vtt_demo>")
add_dependencies(vtt_demo_run_test vtt_demo)  # which depends on every node
foreach(mix cyclonedds fastdds mixed)
  add_test(NAME vtt_demo_${mix}
    COMMAND vtt_demo_run_test --gtest_filter=Vendors/DemoRun.*/${mix})
  set_tests_properties(vtt_demo_${mix} PROPERTIES LABELS "integration;dds;slow" TIMEOUT 400)
endforeach()
add_test(NAME vtt_demo_program COMMAND vtt_demo_run_test --gtest_filter=DemoProgram.*)
set_tests_properties(vtt_demo_program PROPERTIES LABELS "integration;dds;slow" TIMEOUT 400)

# What ROS 2 tools would see of vtt processes: vtt_ros against probe nodes (and the real nodes
# when they exist), vtt_bag record/play, and the npm oracle on a recorded file. Loopback only.
find_program(VTT_NODE node)
if(TARGET vtt_ros AND TARGET vtt_bag AND TARGET vtt_dds_probe_test_support)
  vtt_add_executable(vtt_ros2_probe
    SOURCES ros2_probe.cpp
    LIBS vtt::ros2_bridge vtt::ros2_graph)
  target_include_directories(vtt_ros2_probe PRIVATE ${PROJECT_SOURCE_DIR}/tests/interop)

  vtt_add_test(ros2_graph_test
    SOURCES ros2_graph_test.cpp ros2_test_support.cpp
    LIBS vtt_dds_probe_test_support vtt::ros2 vtt::messages yaml-cpp
    LABELS integration dds slow
    TIMEOUT 600)
  target_include_directories(ros2_graph_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/interop)
  target_compile_definitions(ros2_graph_test PRIVATE
    VTT_ROS="$<TARGET_FILE:vtt_ros>" VTT_BAG="$<TARGET_FILE:vtt_bag>"
    VTT_ROS2_PROBE="$<TARGET_FILE:vtt_ros2_probe>")
  add_dependencies(ros2_graph_test vtt_ros vtt_bag vtt_ros2_probe)

  vtt_add_test(ros2_bag_test
    SOURCES ros2_bag_test.cpp ros2_test_support.cpp
    LIBS vtt_dds_probe_test_support vtt::ros2 vtt::ros2_bag vtt::dds yaml-cpp
    LABELS integration dds slow
    TIMEOUT 600)
  target_include_directories(ros2_bag_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/interop)
  target_compile_definitions(ros2_bag_test PRIVATE
    VTT_ROS="$<TARGET_FILE:vtt_ros>" VTT_BAG="$<TARGET_FILE:vtt_bag>"
    VTT_ROS2_PROBE="$<TARGET_FILE:vtt_ros2_probe>"
    VTT_NODE_EXE="${VTT_NODE}"
    VTT_ORACLE_DIR="${CMAKE_BINARY_DIR}/tests/interop/oracle")
  add_dependencies(ros2_bag_test vtt_ros vtt_bag vtt_ros2_probe)
  if(VTT_NODE)
    set_tests_properties(ros2_bag_test PROPERTIES FIXTURES_REQUIRED vtt_npm_oracle)
  endif()
endif()

# The real node processes (planner, tracker, plant) under vtt_ros.
if(TARGET vtt_ros AND TARGET vtt_planner AND TARGET vtt_tracker AND TARGET vtt_plant_exe
   AND TARGET vtt_dds_probe_test_support)
  vtt_add_test(ros2_nodes_test
    SOURCES ros2_nodes_test.cpp ros2_test_support.cpp
    LIBS vtt_dds_probe_test_support vtt::ros2 yaml-cpp
    LABELS integration dds slow timing
    TIMEOUT 600)
  target_compile_definitions(ros2_nodes_test PRIVATE
    VTT_ROS="$<TARGET_FILE:vtt_ros>" VTT_PLANNER_EXE="$<TARGET_FILE:vtt_planner>"
    VTT_TRACKER_EXE="$<TARGET_FILE:vtt_tracker>" VTT_PLANT_EXE="$<TARGET_FILE:vtt_plant_exe>")
  add_dependencies(ros2_nodes_test vtt_ros vtt_planner vtt_tracker vtt_plant_exe)
endif()

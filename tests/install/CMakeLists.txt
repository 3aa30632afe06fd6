# The installed vtt, as a user gets it (install_test.cpp): a temporary prefix, an outside
# project (consumer/) and the demo launch run from the prefix. About 45 s, most of it the demo
# run: label slow. The demo run shares the resource lock of the other demo tests
# (tests/integration/demo/CMakeLists.txt). Building this test builds everything it installs
# (tools/cmake/VttInstall.cmake adds those dependencies).
vtt_add_test(vtt_install_test
  SOURCES install_test.cpp
  LIBS vtt_launch_test_support
  LABELS install integration dds slow timing
  TIMEOUT 900)
target_compile_definitions(vtt_install_test PRIVATE
  VTT_BUILD_DIR="${PROJECT_BINARY_DIR}"
  VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VTT_CONSUMER_DIR="${CMAKE_CURRENT_SOURCE_DIR}/consumer"
  VTT_CMAKE_COMMAND="${CMAKE_COMMAND}"
  VTT_CMAKE_GENERATOR="${CMAKE_GENERATOR}"
  VTT_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
  VTT_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
set_tests_properties(vtt_install_test PROPERTIES RESOURCE_LOCK vtt_control_loop)

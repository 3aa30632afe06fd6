# Interop oracles nobody here wrote: @mcap/core reads vtt's MCAP files and
# @foxglove/rosmsg2-serialization decodes their messages from the .msg schemas in the file.
# The npm packages (versions pinned by package-lock.json) are installed into the build tree by
# the fixture test below; node and npm come from tools/setup.
find_program(VTT_NODE node)
find_program(VTT_NPM npm)

vtt_add_executable(vtt_interop_write_samples
  SOURCES write_samples.cpp
  LIBS vtt::ros2_bag vtt::dds)

if(VTT_NODE AND VTT_NPM)
  set(_vtt_oracle_dir "${CMAKE_CURRENT_BINARY_DIR}/oracle")
  add_test(NAME ros2_interop_npm_install
    COMMAND ${CMAKE_COMMAND} -E env npm_config_update_notifier=false
            ${CMAKE_COMMAND} "-DSRC=${CMAKE_CURRENT_SOURCE_DIR}" "-DDST=${_vtt_oracle_dir}"
            "-DNPM=${VTT_NPM}" -P "${CMAKE_CURRENT_SOURCE_DIR}/npm_install.cmake")
  set_tests_properties(ros2_interop_npm_install PROPERTIES
    FIXTURES_SETUP vtt_npm_oracle LABELS "interop" TIMEOUT 600)

  add_test(NAME ros2_interop_mcap_oracle
    COMMAND ${CMAKE_COMMAND} "-DWRITER=$<TARGET_FILE:vtt_interop_write_samples>"
            "-DNODE=${VTT_NODE}" "-DDIR=${_vtt_oracle_dir}" "-DSAMPLES=4"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/run_oracle.cmake")
  set_tests_properties(ros2_interop_mcap_oracle PROPERTIES
    FIXTURES_REQUIRED vtt_npm_oracle LABELS "interop" TIMEOUT 300)
else()
  message(STATUS "vtt: node/npm not found, the MCAP interop oracle test is not registered")
endif()

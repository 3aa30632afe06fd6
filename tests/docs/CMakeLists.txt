# The docs test (docs_test.sh): every command in a sh block of every README.md runs as written,
# or its block is marked not runnable with the reason. It runs demos (the control-loop lock) and
# installs the build tree into a temporary HOME: label slow.
add_test(NAME vtt_docs_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(vtt_docs_test PROPERTIES LABELS "docs;integration;dds;slow;timing"
                                              TIMEOUT 900 RESOURCE_LOCK vtt_control_loop)

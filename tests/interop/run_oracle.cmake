# Writes the samples and lets the npm oracle read and decode them; fails on any mismatch.
configure_file("${CMAKE_CURRENT_LIST_DIR}/check_mcap.mjs" "${DIR}/check_mcap.mjs" COPYONLY)
execute_process(COMMAND "${WRITER}" "${DIR}/samples.mcap" "${DIR}/expected.json" "${SAMPLES}"
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sample writer failed (${rc})")
endif()
execute_process(COMMAND "${NODE}" "${DIR}/check_mcap.mjs" "${DIR}/samples.mcap" "${DIR}/expected.json"
  WORKING_DIRECTORY "${DIR}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the npm oracle found mismatches (${rc})")
endif()

# libFuzzer targets (configure with the `fuzz` preset: clang, -DVTT_FUZZ=ON, sanitizers in the
# preset's flags). They live in tests/ because they are tests of components (run briefly by
# tools/test, longer by tools/fuzz); tools/fuzz is the script that runs them.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "VTT_FUZZ=ON needs clang (libFuzzer); use `cmake --preset fuzz`")
endif()

# Only the fuzz executables link libFuzzer's main; the libraries they test get the coverage
# instrumentation from the preset (-fsanitize=fuzzer-no-link).
function(vtt_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE vtt::warnings ${ARG_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

# CDR -> every message type -> validate(), through the vendors' own decoders as their readers
# run them (self-contained: no participant, no network): Fast DDS's generated code (compiled here,
# so instrumented) and Cyclone's (dds_stream ops in libddsc), compared with each other.
vtt_add_fuzzer(vtt_fuzz_messages
  SOURCES message_fuzzer.cpp
  LIBS vtt::dds_fastdds_types vtt::dds_cyclonedds_types)

# YAML -> every configuration reader. The settings readers are compiled in from their node
# folders: linking the node libraries would pull in both DDS backends for four small files.
vtt_add_fuzzer(vtt_fuzz_config
  SOURCES
    config_fuzzer.cpp
    ${PROJECT_SOURCE_DIR}/components/planner/planner_settings.cpp
    ${PROJECT_SOURCE_DIR}/components/tracker/node_settings.cpp
    ${PROJECT_SOURCE_DIR}/components/plant/plant_settings.cpp
    ${PROJECT_SOURCE_DIR}/components/node/wire_time.cpp
  LIBS vtt::scenario vtt::tracking vtt::plant vtt::dds_transport vtt::launcher)

# Seeds for vtt_fuzz_messages (tests/fuzz/corpus/messages is their checked-in output):
#   vtt_fuzz_write_message_seeds tests/fuzz/corpus/messages
add_executable(vtt_fuzz_write_message_seeds write_message_seeds.cpp)
target_link_libraries(vtt_fuzz_write_message_seeds PRIVATE vtt::warnings vtt::dds_fastdds_types)
target_include_directories(vtt_fuzz_write_message_seeds PRIVATE ${PROJECT_SOURCE_DIR}/tests)

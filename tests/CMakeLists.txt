add_subdirectory(unit)
add_subdirectory(integration)
add_subdirectory(interop)
add_subdirectory(docs)
add_subdirectory(install)  # cmake --install into a temporary prefix, used from there
# libFuzzer targets: clang only (the `fuzz` preset); tools/fuzz runs them.
option(VTT_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
if(VTT_FUZZ)
  add_subdirectory(fuzz)
endif()

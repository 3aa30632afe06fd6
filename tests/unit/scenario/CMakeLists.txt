# The MPFR reference (decimal_oracle.hpp) is test-only: the library never links it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(VTT_SCENARIO_MPFR REQUIRED IMPORTED_TARGET mpfr gmp)

vtt_add_test(scenario_unit_test
  SOURCES directed_read_test.cpp scenario_loader_test.cpp tube_file_test.cpp
  LIBS vtt::scenario vtt::map_io PkgConfig::VTT_SCENARIO_MPFR
  LABELS unit
  TIMEOUT 60)
# The shipped scenario files are read from the source tree.
target_compile_definitions(scenario_unit_test PRIVATE VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

vtt_add_test(interval_basic_test
  SOURCES interval_basic_test.cpp duration_test.cpp
  LIBS vtt::core
  LABELS unit)

# The MPFR reference is test-only: the library never links it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(VTT_MPFR REQUIRED IMPORTED_TARGET mpfr gmp)

set(vtt_interval_mpfr_sources
  mpfr_oracle.cpp
  interval_mpfr_arith_test.cpp
  interval_mpfr_elementary_test.cpp
  interval_mpfr_trig_test.cpp)
vtt_add_test(interval_mpfr_test
  SOURCES ${vtt_interval_mpfr_sources}
  LIBS vtt::core PkgConfig::VTT_MPFR
  LABELS unit)
# The same suite with 20x more random inputs (quick suite: scale 0.5).
vtt_add_test(interval_mpfr_sweep_test
  SOURCES ${vtt_interval_mpfr_sources}
  LIBS vtt::core PkgConfig::VTT_MPFR
  LABELS slow
  TIMEOUT 1200)
target_compile_definitions(interval_mpfr_sweep_test PRIVATE VTT_MPFR_SCALE=10)

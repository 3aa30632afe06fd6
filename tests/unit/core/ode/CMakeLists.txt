# MPFR is the test-only high-precision reference (as in tests/unit/core/interval).
find_package(PkgConfig REQUIRED)
pkg_check_modules(VTT_MPFR REQUIRED IMPORTED_TARGET mpfr gmp)
vtt_add_test(taylor_model_test
  SOURCES taylor_model_test.cpp
  LIBS vtt::core PkgConfig::VTT_MPFR
  LABELS unit)
vtt_add_test(validated_integrator_test
  SOURCES validated_integrator_test.cpp
  LIBS vtt::core
  LABELS unit)
vtt_add_test(integrator_soundness_test
  SOURCES integrator_soundness_test.cpp
  LIBS vtt::core
  LABELS unit
  TIMEOUT 600)
vtt_add_test(integrator_inclusion_soundness_test
  SOURCES integrator_inclusion_soundness_test.cpp
  LIBS vtt::core
  LABELS unit
  TIMEOUT 600)

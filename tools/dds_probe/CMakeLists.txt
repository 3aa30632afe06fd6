# dds_probe: writer/reader process used by the multi-process transport tests
# (tests/integration/dds). The sample generator is a library so tests can use it in-process.
vtt_add_library(dds_probe_samples
  SOURCES probe_samples.cpp
  PUBLIC_LIBS vtt::messages)
# The probe includes "tools/dds_probe/...": the repository root is its include root.
target_include_directories(vtt_dds_probe_samples PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)

vtt_add_executable(dds_probe
  SOURCES dds_probe.cpp probe_log.cpp probe_options.cpp type_probe.cpp
  LIBS vtt::dds vtt::dds_probe_samples)

# benchmark programs
if(VTT_BUILD_BENCHMARKS)
  vtt_add_executable(vtt_bench_integrator
    SOURCES bench_integrator.cpp
    LIBS vtt::core)
endif()

# Issue 21, the value of the proof in core: vtt's validated tracker against the same feedback
# without the check and a regulated pure pursuit, same tubes, plant and worst case (no DDS).
vtt_add_library(compare_trackers
  SOURCES pure_pursuit.cpp compared_tracker.cpp run_metrics.cpp compare_loop.cpp
  PUBLIC_LIBS vtt::closed_loop)
# Headers are included as "bench_compare/....hpp" from tools/.
target_include_directories(vtt_compare_trackers PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/tools>)

if(VTT_BUILD_BENCHMARKS)
  vtt_add_executable(vtt_bench_compare
    SOURCES bench_compare_main.cpp compare_figure.cpp
    LIBS vtt::compare_trackers vtt::scenario vtt::figure)
  target_compile_definitions(vtt_bench_compare PRIVATE VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

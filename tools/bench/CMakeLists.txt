# benchmark programs
if(VTT_BUILD_BENCHMARKS)
  vtt_add_executable(vtt_bench_integrator
    SOURCES bench_integrator.cpp
    LIBS vtt::core)
  # maps -> obstacle boxes (issue 16): boxes and times per map, against one box per cell
  vtt_add_executable(vtt_bench_map
    SOURCES bench_map.cpp
    LIBS vtt::map_io)
  target_compile_definitions(vtt_bench_map PRIVATE VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # planner benchmark (issue 4): box-RRT vs OMPL's RRT (libompl-dev) on the same map
  # Only libompl itself: OMPL_LIBRARIES also names boost .so links that only the -dev packages
  # of boost serialization/filesystem provide, which the header-only use here does not need.
  find_package(ompl REQUIRED)
  find_library(VTT_OMPL_LIBRARY NAMES ompl HINTS ${OMPL_LIBRARY_DIRS} REQUIRED)
  vtt_add_executable(vtt_bench_planner
    SOURCES bench_planner.cpp ompl_baseline.cpp
    LIBS vtt::scenario ${VTT_OMPL_LIBRARY})
  target_include_directories(vtt_bench_planner SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  target_compile_definitions(vtt_bench_planner PRIVATE VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # tracker benchmark (issue 5): control-cycle time over closed-loop runs on the reference tube
  vtt_add_executable(vtt_bench_tracker
    SOURCES bench_tracker.cpp
    LIBS vtt::closed_loop vtt::scenario vtt::tracker_node)
  target_compile_definitions(vtt_bench_tracker PRIVATE VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # pose-to-command latency of the running system (issue 7): the real vtt_tracker process
  vtt_add_executable(vtt_bench_latency SOURCES latency_bench.cpp latency_ddsperf.cpp latency_echo.cpp latency_options.cpp latency_plant_peer.cpp latency_process.cpp latency_stall_probe.cpp LIBS vtt::node_runtime vtt::dds vtt::plant vtt::closed_loop vtt::scenario)
  target_compile_definitions(vtt_bench_latency PRIVATE VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" VTT_TRACKER_EXE="$<TARGET_FILE:vtt_tracker>")
  add_dependencies(vtt_bench_latency vtt_tracker)
endif()

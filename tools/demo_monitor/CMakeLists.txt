# The main demo: a monitor library (what a run produced, its verdict, Figure 6) used by vtt_demo
# and by the multi-process tests, and vtt_demo itself, which runs the launch.
vtt_add_library(demo_monitor
  SOURCES
    child_launch.cpp
    demo_monitor.cpp
    figure6.cpp
    launch_output.cpp
    node_status.cpp
    run_record.cpp
    run_summary.cpp
    tube_containment.cpp
  PUBLIC_LIBS vtt::node_runtime vtt::dds vtt::launcher
  PRIVATE_LIBS vtt::figure)
# Headers are included as "demo_monitor/..." from tools/ (as the figure library's are).
target_include_directories(vtt_demo_monitor PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/tools>)

vtt_add_executable(vtt_demo SOURCES demo_main.cpp LIBS vtt::demo_monitor)
target_compile_definitions(vtt_demo PRIVATE
  VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VTT_LAUNCH_EXE="$<TARGET_FILE:vtt_launch>")
# Building vtt_demo builds everything a demo run starts.
add_dependencies(vtt_demo vtt_launch vtt_plant_exe)
foreach(node vtt_planner vtt_tracker)
  if(TARGET ${node})
    add_dependencies(vtt_demo ${node})
  endif()
endforeach()

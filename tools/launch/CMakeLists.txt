# vtt_launch: the launcher, and vtt::launcher, the library of its parts (tested on their own).
vtt_add_library(launcher
  SOURCES
    child_process.cpp
    command_line.cpp
    exec_resolver.cpp
    launch_options.cpp
    launch_parser.cpp
    line_buffer.cpp
    node_entry.cpp
    output_sink.cpp
    process_table.cpp
    ros_namespace.cpp
    run_outcome.cpp
    signal_pipe.cpp
    substitution.cpp
    supervisor.cpp
    timing_check.cpp
    value_reader.cpp
  PUBLIC_LIBS vtt::config
  PRIVATE_LIBS yaml-cpp)
# Headers live here, not under components/, and are included as "launch/...".
target_include_directories(vtt_launcher PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/tools>)

vtt_add_executable(vtt_launch SOURCES main.cpp LIBS vtt::launcher)
# Default for $(find-pkg-share vtt) when run from a build tree (an install uses share/vtt).
target_compile_definitions(vtt_launch PRIVATE VTT_LAUNCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

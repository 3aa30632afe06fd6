# Configuration conventions shared by every component: one YAML loader with file:line:column
# errors, ROS 2 parameter files, ROS 2 command-line arguments and rcutils-style console logging
# (without depending on ROS 2).
vtt_add_library(config
  SOURCES
    config_error.cpp
    config_node.cpp
    log_format.cpp
    log_line_stream.cpp
    log_severity.cpp
    logger.cpp
    node_identity.cpp
    node_log.cpp
    node_parameters.cpp
    parameter_file.cpp
    parameter_set.cpp
    parameter_table.cpp
    path_parameter.cpp
    parameter_value.cpp
    ros_arguments.cpp
    ros_names.cpp
    run_main.cpp
    scalar_text.cpp
    share_dir.cpp
    shared_timing.cpp
    spelling.cpp
    yaml_loader.cpp
  PUBLIC_LIBS yaml-cpp)
# share_dir(): the source tree is where a build tree's programs find config/ and bringup/.
target_compile_definitions(vtt_config PRIVATE VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# What every node process shares and what its peers (the other nodes, the tools, the tests) need
# to know about it: wire time, one header per node's interface (its topics and status keys), so
# that no node includes another node's headers and no tool includes a node's internals, and the
# node's main (command line, --help, error handling, signals).
vtt_add_library(node_runtime
  SOURCES
    node_command_line.cpp
    map_message.cpp
    node_main.cpp
    tube_message.cpp
    wire_time.cpp
  PUBLIC_LIBS vtt::ros2_graph vtt::scenario vtt::dds_transport vtt::config vtt::messages vtt::map)

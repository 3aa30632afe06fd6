# The map server process: a Nav2 map file as /map (nav_msgs/OccupancyGrid).
vtt_add_library(map_server_node
  SOURCES map_server_node.cpp
  PUBLIC_LIBS vtt::node_runtime vtt::map_io vtt::dds vtt::ros2_graph vtt::config)

vtt_add_executable(vtt_map_server SOURCES main.cpp LIBS vtt::map_server_node)

# Occupancy-grid maps (nav_msgs/OccupancyGrid as plain data): Nav2 map_server's pixel rules and
# the grid -> obstacle boxes merge. No I/O (components/map_io reads map files).
vtt_add_library(map
  SOURCES
    cell_rectangles.cpp
    grid_boxes.cpp
    occupancy_rule.cpp
  PUBLIC_LIBS vtt::core)

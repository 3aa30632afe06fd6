add_subdirectory(core)
add_subdirectory(config)
add_subdirectory(scenario)
add_subdirectory(map_io)  # map files (Nav2 map_server format) -> vtt::map grids
add_subdirectory(dds)
add_subdirectory(ros2)
if(TARGET vtt::dds)
  add_subdirectory(node)  # what every node shares: wire time, each node's interface
  add_subdirectory(plant)  # the plant process (needs the DDS backends)
  add_subdirectory(planner)  # the planner process (needs the DDS backends)
  add_subdirectory(tracker)  # the tracker process (needs the DDS backends)
  add_subdirectory(map_server)  # the map server process (a Nav2 map file as /map)
endif()

# tests for tests/integration
add_subdirectory(launch)
add_subdirectory(dds)
if(TARGET vtt::plant_node)
  add_subdirectory(plant)
endif()
if(TARGET vtt::planner_node)
  add_subdirectory(planner)
endif()
if(TARGET vtt::tracker_node)
  add_subdirectory(tracker)
endif()
add_subdirectory(ros2)
if(TARGET vtt::demo_monitor)
  add_subdirectory(demo)
endif()
add_subdirectory(rogue)
add_subdirectory(faults)  # needs demo_monitor and every node: guarded inside
add_subdirectory(config_errors)  # bad files given to every executable that reads config

# tests for tests/integration
add_subdirectory(launch)
add_subdirectory(dds)
if(TARGET vtt::plant_node)
  add_subdirectory(plant)
endif()
if(TARGET vtt::planner_node)
  add_subdirectory(planner)
endif()

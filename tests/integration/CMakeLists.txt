# tests for tests/integration
add_subdirectory(launch)
add_subdirectory(dds)
if(TARGET vtt::plant_node)
  add_subdirectory(plant)
  # The timing rule every process test uses (README.md), against the plant's refusal reasons.
  vtt_add_test(vtt_timing_rule_test SOURCES timing_rule_test.cpp LIBS vtt::plant_node
               LABELS integration TIMEOUT 30)
endif()
if(TARGET vtt::planner_node)
  add_subdirectory(planner)
  add_subdirectory(map)  # map server -> /map -> planner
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

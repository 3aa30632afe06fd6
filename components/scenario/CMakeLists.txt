# Scenario and tube files (YAML via vtt::config): the I/O that core must not do.
vtt_add_library(scenario
  SOURCES
    directed_read.cpp
    planner_params_loader.cpp
    scenario_loader.cpp
    tube_file.cpp
  PUBLIC_LIBS vtt::planning vtt::config
  PRIVATE_LIBS vtt::map_io)

vtt_add_test(planning_unit_test
  SOURCES
    box_rrt_goal_obstacle_test.cpp
    box_rrt_test.cpp
    dubins_inclusion_propagator_test.cpp
    tube_check_test.cpp
    validity_checker_test.cpp
  LIBS vtt::planning
  LABELS unit
  TIMEOUT 120)

vtt_add_test(planning_validation_test
  SOURCES reference_validation_test.cpp success_rate_test.cpp
  LIBS vtt::planning
  LABELS unit
  TIMEOUT 300)

# The paving's proof of unsolvability against a grid witness, and on the shipped scenario files.
vtt_add_test(planning_paving_test
  SOURCES free_space_paving_test.cpp
  LIBS vtt::planning vtt::scenario
  LABELS unit
  TIMEOUT 120)
target_compile_definitions(planning_paving_test PRIVATE VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The obstacle index against the linear scan, on random worlds and on both shipped maps.
vtt_add_test(planning_obstacle_index_test
  SOURCES obstacle_index_test.cpp
  LIBS vtt::planning vtt::map_io
  LABELS unit
  TIMEOUT 120)
target_compile_definitions(planning_obstacle_index_test PRIVATE VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

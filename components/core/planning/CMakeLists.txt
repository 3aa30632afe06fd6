# Box-RRT planning (and the scenario struct in core/scenario, header only): middleware-free and
# I/O-free like the rest of core; its own library so that core's numerics build without it.
vtt_add_library(planning
  SOURCES
    box_rrt.cpp
    dubins_inclusion_propagator.cpp
    edge_propagator.cpp
    free_space_paving.cpp
    integrator_edge_propagator.cpp
    obstacle_index.cpp
    planner_status.cpp
    random.cpp
    termination_condition.cpp
    tube_check.cpp
    validity_checker.cpp
  PUBLIC_LIBS vtt::core)

# The planner process: the node logic in a library (tests drive it with a recording publisher),
# the DDS publisher, and a main of a few lines.
vtt_add_library(planner_node
  SOURCES
    dds_plan_publisher.cpp
    goal_request.cpp
    plan_messages.cpp
    planner_node.cpp
    planner_settings.cpp
  PUBLIC_LIBS vtt::node_runtime vtt::planning vtt::scenario vtt::dds vtt::ros2_graph vtt::config)

vtt_add_executable(vtt_planner SOURCES main.cpp LIBS vtt::planner_node)

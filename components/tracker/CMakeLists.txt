# The tracker process: the loop logic and the DDS node in a library (tests drive the loop with
# explicit times), and a main of a few lines.
vtt_add_library(tracker_node
  SOURCES
    node_settings.cpp
    tracker_loop.cpp
    tracker_messages.cpp
    tracker_node.cpp
    tube_intake.cpp
  PUBLIC_LIBS vtt::tracking vtt::node_runtime vtt::dds vtt::ros2_graph vtt::config vtt::scenario)

vtt_add_executable(vtt_tracker SOURCES main.cpp LIBS vtt::tracker_node)

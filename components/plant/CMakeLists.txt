# The plant process: the node class in a library (tests drive it), and a main of a few lines.
# The executable is called vtt_plant; its target has another name because vtt_plant is the
# library of the in-process simulation (components/core/plant).
vtt_add_library(plant_node
  SOURCES
    command_gate.cpp
    plant_controller.cpp
    plant_node.cpp
    plant_settings.cpp
    plant_status.cpp
    tube_check.cpp
  PUBLIC_LIBS vtt::node_runtime vtt::plant vtt::tracking vtt::planning vtt::dds vtt::ros2_graph vtt::config vtt::scenario)

vtt_add_executable(vtt_plant_exe SOURCES main.cpp LIBS vtt::plant_node)
set_target_properties(vtt_plant_exe PROPERTIES OUTPUT_NAME vtt_plant)

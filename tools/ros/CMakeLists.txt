# vtt_ros: ros2 node/topic commands for people without ROS 2 (and for the tests).
if(TARGET vtt::ros2_graph AND TARGET vtt::ros2_bridge)
  vtt_add_executable(vtt_ros
    SOURCES
      main.cpp
      graph_session.cpp
      graph_commands.cpp
      stream_commands.cpp
    LIBS vtt::ros2_bridge vtt::ros2 vtt::ros2_graph)
  target_include_directories(vtt_ros PRIVATE ${PROJECT_SOURCE_DIR})
endif()

# vtt_bag: rosbag2-style MCAP recorder, player and summary (info).
if(TARGET vtt::ros2_graph AND TARGET vtt::ros2_bridge)
  vtt_add_executable(vtt_bag
    SOURCES
      main.cpp
      bag_info.cpp
      recorder.cpp
      player.cpp
      signals.cpp
    LIBS vtt::ros2_bag vtt::ros2_bridge vtt::ros2_graph)
  target_include_directories(vtt_bag PRIVATE ${PROJECT_SOURCE_DIR})
endif()

# vtt as a ROS 2 user drives it (issue 16): the map from a map server on /map, goals from rviz's
# "2D Goal Pose" on /goal_pose, one after the other. The planner plans each goal from the robot's
# latest pose enclosure; the tracker switches to the new tube once the robot stands at the
# previous goal; the plant (standing in for the base) waits at each goal for the next tube
# (after_goal: wait). Runs until SIGINT (Ctrl-C).
#   vtt_launch bringup/robot.launch.yaml [map:=FILE] [scenario:=FILE] [seed:=N]
# Then send goals with rviz's 2D Goal Pose tool (frame map), or from any ROS 2 node publishing
# geometry_msgs/msg/PoseStamped on /goal_pose (e.g. `ros2 topic pub --once /goal_pose ...`).
launch:
  - arg: {name: scenario, default: $(find-pkg-share vtt)/config/scenarios/depot.yaml, description: "start, bounds and tuning (its map is the tracker's and the plant's)"}
  - arg: {name: map, default: $(find-pkg-share vtt)/config/maps/depot.yaml, description: "the map vtt_map_server serves on /map"}
  - arg: {name: seed, default: "1", description: "the plant's disturbance, sensor offsets and true start"}
  - arg: {name: dds, default: cyclonedds, description: "fastdds or cyclonedds, every node"}
  - let: {name: cfg, value: $(find-pkg-share vtt)/config}
  - node:
      exec: vtt_map_server
      name: map_server
      param: [{from: $(var cfg)/map_server.yaml}, {name: yaml_filename, value: $(var map)}]
      on_exit: shutdown
      dds: $(var dds)
  - node:
      exec: vtt_planner
      name: planner
      args: "--scenario $(var scenario)"
      param: [{from: $(var cfg)/planner.yaml}, {name: map_source, value: topic}, {name: goal_source, value: topic}]
      on_exit: shutdown
      dds: $(var dds)
  - node:
      exec: vtt_tracker
      name: tracker
      args: "--scenario $(var scenario)"
      param: [{from: $(var cfg)/timing.yaml}, {from: $(var cfg)/tracker.yaml}]
      on_exit: shutdown
      dds: $(var dds)
  - node:
      exec: vtt_plant
      name: plant
      args: "--scenario $(var scenario)"
      param: [{from: $(var cfg)/timing.yaml}, {from: $(var cfg)/plant.yaml}, {name: seed, value: $(var seed)}, {name: after_goal, value: wait}]
      on_exit: shutdown
      dds: $(var dds)

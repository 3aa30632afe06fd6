# Parameters of the planner process (vtt_planner --help lists them all). ROS 2 parameter file:
#   vtt_planner --ros-args --params-file config/planner.yaml
# Relative paths are relative to this file's folder.
/**/planner:  # every node named planner, in any namespace (-r __ns:=/robot1 -> /robot1/planner)
  ros__parameters:
    scenario_file: scenarios/reference.yaml  # map, start, goal, bounds and the planner's tuning
    qos_file: qos/vtt.yaml                   # profiles "tube", "markers", "status"
    frame_id: map
    # Wall-clock budget on top of the scenario's iteration budget: a bounded wait for the other
    # processes. The iteration budget alone decides when it does not bite (same seed, same tube).
    max_time_s: 10.0
    status_period_s: 1.0
    exit_after_s: 0.0    # stay alive until SIGINT/SIGTERM: the tube is transient local
    # Goals at run time (a ROS 2 robot): with goal_source: topic the planner waits for goals on
    # /goal_pose (rviz's 2D Goal Pose) and plans each one from the robot's latest enclosure on
    # /vtt/pose; a goal outside the workspace or in an obstacle is refused (log, /diagnostics).
    goal_source: scenario            # scenario | topic
    goal_tolerance_m: 0.5            # goal box = position +- this in x and y (> the tracking margin)
    # goal_heading_tolerance_rad: 0.2  # heading = the goal's yaw +- this; unset: any heading
